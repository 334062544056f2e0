#pragma once
// What the reliability tests ask of a refused input: the InputError's message.
#include <string>

#include <gtest/gtest.h>

#include "util/error.hpp"

namespace glint::test {

// The InputError's message, or a test failure when none is thrown.
template <typename F>
std::string input_error_of(F&& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    ADD_FAILURE() << "no InputError";
    return {};
}

}  // namespace glint::test
