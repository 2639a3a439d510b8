#pragma once

#include <array>
#include <cstdint>
#include <string>

/// The BRAND sampling pattern: 256 point pairs, each point uniform in a disc of radius 24 px
/// (the distribution of the original BRAND table, research notes section 1.2), rounded to whole
/// pixels. The table used at run time is generated data (brand_pattern_table.inc), written by
/// `dve_generate_brand_pattern` from GenerateBrandPattern(kBrandPatternSeed); a test checks that
/// the two agree.
namespace dve {

struct BrandPair {
  std::int8_t x1, y1, x2, y2;  ///< offsets from the keypoint at scale 1 [px], image axes
};

inline constexpr int kBrandPairCount = 256;
inline constexpr int kBrandPatternRadiusPx = 24;
inline constexpr std::uint64_t kBrandPatternSeed = 0x42524144'32303138ULL;  // "BRAD2018"

using BrandPattern = std::array<BrandPair, kBrandPairCount>;

/// The stored pattern.
const BrandPattern& StoredBrandPattern();

/// Draws a pattern: points by rejection sampling in the square [-r, r]^2, rounded, kept when the
/// rounded point lies in the disc; a pair's two points differ. SplitMix64 gives the bits, so the
/// result depends on nothing but the seed.
BrandPattern GenerateBrandPattern(std::uint64_t seed, int radius_px = kBrandPatternRadiusPx);

/// C++ source of a pattern as an initialiser list (the body of brand_pattern_table.inc).
std::string BrandPatternSource(const BrandPattern& pattern);

}  // namespace dve
