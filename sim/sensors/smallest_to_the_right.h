#pragma once

/// The D435 model's occlusion scan: for every pixel of a row, the smallest value to its right.
namespace dve {

/// Which implementation SmallestToTheRight uses (the choice changes no output; tests compare
/// them).
enum class ScanPath { kFastest, kScalar };

/// For c in [0, n): smallest[c] = min of x[c + 1 .. n - 1], +infinity for c = n - 1. `x` holds
/// no NaN. The AVX2 path takes eight pixels at a time where x rises through them; the scalar
/// path scans in blocks of four.
void SmallestToTheRight(const float* x, int n, float* smallest,
                        ScanPath path = ScanPath::kFastest);

}  // namespace dve
