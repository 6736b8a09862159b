// The real STEP parts of ../shared/corpus/real, for tests that check invariants on
// every one of them.
#ifndef SHELLSEG_TESTS_CORE_CORPUS_H_
#define SHELLSEG_TESTS_CORE_CORPUS_H_

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace shellseg::corpus {

inline std::filesystem::path CorpusDir() {
  return std::filesystem::path(SHELLSEG_SOURCE_DIR) / ".." / "shared" / "corpus" / "real";
}

// Every STEP file of the corpus, sorted; empty if the folder is missing.
inline std::vector<std::filesystem::path> CorpusFiles() {
  std::vector<std::filesystem::path> files;
  if (!std::filesystem::exists(CorpusDir())) return files;
  for (const auto& entry : std::filesystem::directory_iterator(CorpusDir())) {
    const std::string ext = entry.path().extension().string();
    if (ext == ".step" || ext == ".stp" || ext == ".STEP") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

inline std::string ReadBytes(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

}  // namespace shellseg::corpus

#endif  // SHELLSEG_TESTS_CORE_CORPUS_H_
