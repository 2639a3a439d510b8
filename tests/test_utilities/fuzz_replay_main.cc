// The main of a fuzz target in builds without libFuzzer: runs LLVMFuzzerTestOneInput once on each
// file named on the command line, as a libFuzzer binary does when given files, so the inputs that
// once crashed a target stay regression tests in every build (dve_fuzz_target).
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <iostream>
#include <iterator>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    std::ifstream file(argv[i], std::ios::binary);
    if (!file) {
      std::cerr << argv[i] << ": cannot open the fuzz input\n";
      return 2;
    }
    const std::vector<char> bytes((std::istreambuf_iterator<char>(file)), {});
    std::cout << "Running: " << argv[i] << " (" << bytes.size() << " bytes)\n";
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  }
  std::cout << "Executed " << argc - 1 << " inputs\n";
  return 0;
}
