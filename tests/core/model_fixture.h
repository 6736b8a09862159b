// Building a Model from an OCCT-modelled shape in a test: the build must succeed (a
// failure is reported as a test failure and returns null, so the test stops at its
// ASSERT_NE on the result).
#ifndef SHELLSEG_TESTS_CORE_MODEL_FIXTURE_H_
#define SHELLSEG_TESTS_CORE_MODEL_FIXTURE_H_

#include <memory>

#include <TopoDS_Shape.hxx>

#include "core/model.h"
#include "core/params.h"
#include "gtest/gtest.h"

namespace shellseg::model_test {

inline std::unique_ptr<Model> BuildOrDie(const TopoDS_Shape& shape) {
  auto model = Model::Build(shape, Params{});
  EXPECT_TRUE(model.ok()) << model.status();
  return model.ok() ? std::move(*model) : nullptr;
}

}  // namespace shellseg::model_test

#endif  // SHELLSEG_TESTS_CORE_MODEL_FIXTURE_H_
