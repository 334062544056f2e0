#include "reference/undefined_ops.hpp"

namespace glint {

std::string undefined_op_name(UndefinedOp op) {
    switch (op) {
        case kNormalizeZero: return "normalize of a zero vector";
        case kPowUndefined: return "pow(x, y) with x < 0, or x = 0 and y <= 0";
        case kRoundingDecides: return "a value fp32 rounding decides (derivatives of a varying that hardly varies)";
    }
    return "?";
}

}  // namespace glint
