#pragma once
// How far a student's image may be from the reference. The default follows
// from 8-bit quantisation: half an LSB for the rounding of the reference's
// exact value, half an LSB for a correct fp32 evaluation of the same model.
namespace glint {

struct Tolerance {
    double lsb = 1.0;                    // per channel, in units of 1/255
    long max_failing_pixels = 0;         // pixels beyond `lsb` that still pass the case
    double coverage_margin = 1.0 / 16.0; // pixels: sample-ownership uncertainty at edges
};

}  // namespace glint
