#pragma once
// RFC 4648 base64: images travel this way from Chromium's page (its btoa) and
// from an isolated child to its parent, and sit in a self-contained HTML page.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace glint {

std::string encode_base64(const uint8_t* data, size_t size);
inline std::string encode_base64(std::string_view bytes) {
    return encode_base64(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
}
// Skips line breaks and spaces; throws std::runtime_error on any other bad input.
std::vector<uint8_t> decode_base64(std::string_view text);

}  // namespace glint
