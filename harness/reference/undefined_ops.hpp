#pragma once
// Operations GLSL ES 3.00 leaves undefined, recorded while the reference
// evaluates a pixel: the pixel then gets no verdict, and a warning names the
// operation. Recording goes to the innermost UndefinedScope on this thread, so
// the term functions keep the handout's signatures.
#include <cstdint>
#include <string>

namespace glint {

enum UndefinedOp : uint8_t {
    kNormalizeZero = 1 << 0,   // normalize() of a zero vector (incl. a zero-area face normal, l + v = 0)
    kPowUndefined = 1 << 1,    // pow(x, y) with x < 0, or x = 0 and y <= 0
    // Not GLSL's but a formulation's own: fp32 rounding decides the value (the
    // derivatives of a varying that hardly varies across the face), so the
    // formulation predicts nothing there. Only a mistake sets it; the judge
    // keeps it for that mistake (diagnose/judge.cpp).
    kRoundingDecides = 1 << 2,
};

std::string undefined_op_name(UndefinedOp op);

class UndefinedScope {
public:
    UndefinedScope() : outer_(current_) { current_ = this; }
    ~UndefinedScope() { current_ = outer_; }
    UndefinedScope(const UndefinedScope&) = delete;
    UndefinedScope& operator=(const UndefinedScope&) = delete;
    uint8_t ops() const { return ops_; }
    void clear() { ops_ = 0; }

    static void record(UndefinedOp op) {
        if (current_) current_->ops_ |= op;
    }

private:
    // Inline: a scope opens and closes around every sample the reference evaluates.
    static inline thread_local UndefinedScope* current_ = nullptr;
    uint8_t ops_ = 0;
    UndefinedScope* outer_;
};

}  // namespace glint
