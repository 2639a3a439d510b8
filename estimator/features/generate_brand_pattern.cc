// Writes the stored BRAND sampling pattern: brand_pattern_table.inc is this program's output.
//   dve_generate_brand_pattern > estimator/features/brand_pattern_table.inc
#include <iostream>

#include "estimator/features/brand_pattern.h"

int main() {
  std::cout << dve::BrandPatternSource(dve::GenerateBrandPattern(dve::kBrandPatternSeed));
  return 0;
}
