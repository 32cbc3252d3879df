// Plain main() for the fuzz targets: runs LLVMFuzzerTestOneInput once on every file in the
// directories (or files) given, so the committed corpus and the regression inputs are checked
// by every build, with any compiler. Missing directories are skipped (regressions may be empty).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <algorithm>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

int runFile(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    std::fprintf(stderr, "replay: cannot open %s\n", file.c_str());
    return 1;
  }
  const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // A copy in its own allocation, so out-of-bounds reads are caught as in the fuzzer.
  std::vector<std::uint8_t> owned(bytes.begin(), bytes.end());
  LLVMFuzzerTestOneInput(owned.data(), owned.size());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  int errors = 0;
  std::size_t count = 0;
  for (int i = 1; i < argc; ++i) {
    const fs::path arg(argv[i]);
    if (fs::is_regular_file(arg)) {
      errors += runFile(arg);
      ++count;
    } else if (fs::is_directory(arg)) {
      std::vector<fs::path> files;
      for (const auto& e : fs::directory_iterator(arg)) {
        if (e.is_regular_file() && e.path().filename().string().front() != '.') files.push_back(e.path());
      }
      std::sort(files.begin(), files.end());
      for (const auto& f : files) {
        errors += runFile(f);
        ++count;
      }
    }
  }
  std::printf("replay: %zu inputs, %d unreadable\n", count, errors);
  if (count == 0) {
    std::fprintf(stderr, "replay: no inputs found\n");
    return 1;
  }
  return errors == 0 ? 0 : 1;
}
