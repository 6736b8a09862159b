// Building a Model from an OCCT-modelled shape in a test: the build must succeed (a
// failure is reported as a test failure and returns null, so the test stops at its
// ASSERT_NE on the result).
#ifndef SHELLSEG_TESTS_CORE_MODEL_FIXTURE_H_
#define SHELLSEG_TESTS_CORE_MODEL_FIXTURE_H_

#include <cstddef>
#include <functional>
#include <limits>
#include <memory>
#include <string>

#include <TopoDS_Shape.hxx>

#include "core/model.h"
#include "core/params.h"
#include "core/step_loader.h"
#include "gtest/gtest.h"
#include "tests/core/corpus.h"

namespace shellseg::model_test {

inline std::unique_ptr<Model> BuildOrDie(const TopoDS_Shape& shape) {
  auto model = Model::Build(shape, Params{});
  EXPECT_TRUE(model.ok()) << model.status();
  return model.ok() ? std::move(*model) : nullptr;
}

// Calls `check(model, part, file name)` for every solid of the first `max_files` files of
// the real corpus (all of them by default). A missing corpus, a file that does not load or
// a solid that does not build fails the test and ends the walk.
using CorpusModelCheck = std::function<void(const Model&, const Part&, const std::string&)>;
inline void ForEachCorpusModel(const CorpusModelCheck& check,
                               size_t max_files = std::numeric_limits<size_t>::max()) {
  const std::vector<std::filesystem::path> files = corpus::CorpusFiles();
  ASSERT_FALSE(files.empty()) << "no corpus at " << corpus::CorpusDir();
  for (size_t i = 0; i < files.size() && i < max_files; ++i) {
    auto loaded = LoadStep(corpus::ReadBytes(files[i]));
    ASSERT_TRUE(loaded.ok()) << files[i] << ": " << loaded.status();
    for (const Part& part : loaded->parts) {
      const std::unique_ptr<Model> model = BuildOrDie(part.shape);
      ASSERT_NE(model, nullptr) << files[i];
      check(*model, part, files[i].filename().string());
    }
  }
}

}  // namespace shellseg::model_test

#endif  // SHELLSEG_TESTS_CORE_MODEL_FIXTURE_H_
