#include "reference/undefined_ops.hpp"

namespace glint {
namespace {
thread_local UndefinedScope* current = nullptr;
}

std::string undefined_op_name(UndefinedOp op) {
    switch (op) {
        case kNormalizeZero: return "normalize of a zero vector";
        case kPowUndefined: return "pow(x, y) with x < 0, or x = 0 and y <= 0";
    }
    return "?";
}

UndefinedScope::UndefinedScope() : outer_(current) { current = this; }
UndefinedScope::~UndefinedScope() { current = outer_; }

void UndefinedScope::record(UndefinedOp op) {
    if (current) current->ops_ |= op;
}

}  // namespace glint
