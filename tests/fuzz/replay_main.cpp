// Corpus replay for the ordinary builds: feeds every file named on the command line, or found
// (recursively) in a directory named there, to the harness's LLVMFuzzerTestOneInput, once each
// and in sorted order. The fuzz preset links libFuzzer's own main instead (docs/fuzzing.md).
//
// Exit status: 0 when every input ran; 1 when an input cannot be read or no input was found (a
// replay that ran nothing must not pass). A harness that finds a violated invariant aborts.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <system_error>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

namespace fs = std::filesystem;

bool collect(const fs::path& path, std::vector<fs::path>& files) {
  std::error_code ec;
  if (fs::is_regular_file(path, ec)) {
    files.push_back(path);
    return true;
  }
  if (!fs::is_directory(path, ec)) {
    std::fprintf(stderr, "replay: '%s' is neither a file nor a directory\n", path.c_str());
    return false;
  }
  for (fs::recursive_directory_iterator it(path, ec), end; !ec && it != end; it.increment(ec)) {
    if (it->is_regular_file(ec)) files.push_back(it->path());
  }
  if (ec) {
    std::fprintf(stderr, "replay: cannot list '%s': %s\n", path.c_str(), ec.message().c_str());
    return false;
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s FILE_OR_DIRECTORY...\n", argv[0]);
    return 1;
  }
  std::vector<fs::path> files;
  for (int i = 1; i < argc; ++i) {
    if (!collect(argv[i], files)) return 1;
  }
  if (files.empty()) {
    std::fprintf(stderr, "replay: no input files found\n");
    return 1;
  }
  std::sort(files.begin(), files.end());
  for (const fs::path& file : files) {
    std::ifstream in(file, std::ios::binary);
    // Exactly the file's bytes on the heap, so ASan sees any read past the end of the input.
    const std::vector<std::uint8_t> input((std::istreambuf_iterator<char>(in)),
                                          std::istreambuf_iterator<char>());
    if (!in || in.bad()) {
      std::fprintf(stderr, "replay: cannot read '%s'\n", file.c_str());
      return 1;
    }
    static const std::uint8_t kNoBytes = 0;  // libFuzzer, too, never passes a null pointer
    LLVMFuzzerTestOneInput(input.empty() ? &kNoBytes : input.data(), input.size());
  }
  std::printf("replay: %zu inputs ran\n", files.size());
  return 0;
}
