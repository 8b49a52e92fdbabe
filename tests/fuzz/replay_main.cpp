// A main() for the fuzz targets outside a libFuzzer build: runs LLVMFuzzerTestOneInput
// once on every file named on the command line (folders: every file inside), so the
// committed corpus, with every input that ever crashed a target, is a regression test in
// every build. Arguments starting with '-' are libFuzzer options and are ignored, so the
// same ctest command line works with a libFuzzer binary (-runs=0 runs the corpus once).
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

bool run_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    std::fprintf(stderr, "error: cannot open %s\n", path.string().c_str());
    return false;
  }
  const std::vector<char> bytes{std::istreambuf_iterator<char>(in), {}};
  LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || std::string(argv[1]) == "--help") {
    std::printf("usage: %s [-libfuzzer-option...] FILE|FOLDER...\n"
                "Runs this fuzz target once on every input file (regression replay).\n",
                argv[0]);
    return argc < 2 ? 2 : 0;
  }
  int ran = 0;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (!arg.empty() && arg[0] == '-') continue;
    std::vector<std::filesystem::path> files;
    if (std::filesystem::is_directory(arg)) {
      for (const auto& e : std::filesystem::directory_iterator(arg)) {
        if (e.is_regular_file()) files.push_back(e.path());
      }
    } else {
      files.push_back(arg);
    }
    for (const auto& f : files) {
      if (!run_file(f)) return 1;
      ++ran;
    }
  }
  if (ran == 0) {
    std::fprintf(stderr, "error: no input files\n");
    return 1;
  }
  std::printf("ran %d inputs, no crash\n", ran);
  return 0;
}
