#pragma once

#include <cstddef>

#include "sim/random/random_stream.h"

namespace dve {

/// A standard normal drawn from `stream` with Marsaglia and Tsang's ziggurat (256 layers).
///
/// Exact like RandomStream::Normal (Box-Muller) but about four times cheaper (4 ns against
/// 17 ns a draw, measured on the project machine), for the models
/// that need one normal per pixel. Uses one 64-bit output per draw in 98.5 % of cases: the low
/// 8 bits pick the layer, bit 8 the sign and the top 53 bits the position in the layer.
double ZigguratNormal(RandomStream& stream);

/// Fills `count` floats with standard normals: the same ziggurat, with two draws from each
/// 64-bit output (23 bits of position in the layer each, the resolution of a float).
void FillZigguratNormals(float* out, std::size_t count, RandomStream& stream);

/// Where the ziggurat's tail begins (solved at first use; Marsaglia and Tsang give 3.6541528853610088).
double ZigguratTailStart();

}  // namespace dve
