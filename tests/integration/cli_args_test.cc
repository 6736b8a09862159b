// Unit tests of the CLI's pieces that the end-to-end tests reach only partly: the
// command-line parser, the exit-code mapping, batch's exit rule and input listing.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "absl/flags/flag.h"
#include "client/batch.h"
#include "client/exit_codes.h"
#include "client/flags.h"
#include "client/options.h"

namespace shellseg::cli {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::Pair;

class FlagReset : public ::testing::Test {
 protected:
  void TearDown() override {
    absl::SetFlag(&FLAGS_chunk_size, 256 * 1024);
    absl::SetFlag(&FLAGS_json, false);
    absl::SetFlag(&FLAGS_progress, true);
    absl::SetFlag(&FLAGS_out, "");
    absl::SetFlag(&FLAGS_solids, {});
    absl::SetFlag(&FLAGS_draft_angle_deg, std::nullopt);
    absl::SetFlag(&FLAGS_gap_tilt_deg, std::nullopt);
    absl::SetFlag(&FLAGS_opening_direction, std::nullopt);
    absl::SetFlag(&FLAGS_auto_opening_direction, std::nullopt);
    absl::SetFlag(&FLAGS_opening_grid_lines, std::nullopt);
    absl::SetFlag(&FLAGS_deadline, absl::InfiniteDuration());
  }
};

absl::StatusOr<CommandLine> Parse(std::vector<const char*> args) {
  args.insert(args.begin(), "shellseg");
  return ParseCommandLine(static_cast<int>(args.size()), args.data());
}

TEST_F(FlagReset, AcceptsHyphenAndUnderscoreNamesAndBothValueForms) {
  absl::StatusOr<CommandLine> cl =
      Parse({"recognize", "--chunk-size=4096", "part.step", "--out", "x.json", "--json",
             "--draft_angle_deg", "-0", "--deadline=1500ms"});
  ASSERT_TRUE(cl.ok()) << cl.status();
  EXPECT_EQ(cl->subcommand, "recognize");
  EXPECT_THAT(cl->positional, ElementsAre("part.step"));
  EXPECT_EQ(absl::GetFlag(FLAGS_chunk_size), 4096);
  EXPECT_EQ(absl::GetFlag(FLAGS_out), "x.json");
  EXPECT_TRUE(absl::GetFlag(FLAGS_json));
  EXPECT_EQ(absl::GetFlag(FLAGS_draft_angle_deg), 0.0);
  EXPECT_EQ(absl::GetFlag(FLAGS_deadline), absl::Milliseconds(1500));
  EXPECT_THAT(cl->given_flags,
              ElementsAre(Pair("chunk_size", "4096"), Pair("out", "x.json"), Pair("json", "true"),
                          Pair("draft_angle_deg", "-0"), Pair("deadline", "1500ms")));
}

TEST_F(FlagReset, NegatedBooleansAndTheDoubleDash) {
  absl::StatusOr<CommandLine> cl = Parse({"batch", "--noprogress", "--", "--odd-name.step"});
  ASSERT_TRUE(cl.ok()) << cl.status();
  EXPECT_FALSE(absl::GetFlag(FLAGS_progress));
  EXPECT_THAT(cl->positional, ElementsAre("--odd-name.step"));
  EXPECT_FALSE(Parse({"batch", "--noprogress=true"}).ok());
}

TEST_F(FlagReset, RejectsWhatItCannotApply) {
  EXPECT_THAT(std::string(Parse({"recognize", "--bogus"}).status().message()),
              HasSubstr("unknown flag --bogus"));
  EXPECT_THAT(std::string(Parse({"recognize", "--chunk_size=big"}).status().message()),
              HasSubstr("bad value for --chunk_size"));
  EXPECT_THAT(std::string(Parse({"recognize", "--out"}).status().message()),
              HasSubstr("--out needs a value"));
  // Flags of libraries linked into the binary are not part of the CLI.
  EXPECT_FALSE(Parse({"recognize", "--flagfile=x"}).ok());
}

TEST_F(FlagReset, HelpAndVersion) {
  EXPECT_TRUE(Parse({"-h"})->help);
  EXPECT_TRUE(Parse({"recognize", "--help"})->help);
  EXPECT_TRUE(Parse({"--version"})->version);
  const std::string help = HelpText("shellseg");
  EXPECT_THAT(help, HasSubstr("--draft_angle_deg (default 3)"));
  EXPECT_THAT(help, HasSubstr("--opening_direction (default 0,0,1)"));
  EXPECT_THAT(help, HasSubstr("--auto_opening_direction (default on unless "
                              "--opening_direction is given)"));
  EXPECT_THAT(help, HasSubstr("--opening_grid_lines (default 576)"));
  EXPECT_THAT(help, HasSubstr("--gap_tilt_deg (default 10)"));
  EXPECT_THAT(help, HasSubstr("Exit codes:"));
}

TEST_F(FlagReset, OptionsCarryOnlyTheGivenParameters) {
  ASSERT_TRUE(
      Parse({"recognize", "--solids=2,0", "--opening_direction=0,-2,0", "--draft_angle_deg=5"})
          .ok());
  absl::StatusOr<v1::RecognizeOptions> options = OptionsFromFlags();
  ASSERT_TRUE(options.ok()) << options.status();
  EXPECT_THAT(options->solids(), ElementsAre(2, 0));
  EXPECT_EQ(options->opening_direction().y(), -2);
  EXPECT_TRUE(options->has_draft_angle_deg());
  EXPECT_FALSE(options->has_inclined_angle_deg());
  EXPECT_THAT(options->request_id(), HasSubstr("shellseg-cli-"));

  ASSERT_TRUE(Parse({"recognize", "--draft_angle_deg=31"}).ok());
  EXPECT_THAT(std::string(OptionsFromFlags().status().message()),
              HasSubstr("draft_angle_deg = 31 is out of range"));

  // Parse leaves earlier flags set: clear the bad draft angle first.
  absl::SetFlag(&FLAGS_draft_angle_deg, std::nullopt);
  ASSERT_TRUE(Parse({"recognize", "--gap_tilt_deg=5"}).ok());
  options = OptionsFromFlags();
  ASSERT_TRUE(options.ok()) << options.status();
  ASSERT_TRUE(options->has_gap_tilt_deg());
  EXPECT_EQ(options->gap_tilt_deg(), 5);
}

// --auto_opening_direction is tri-state: unset leaves the field unset (the server's
// rule: on unless a direction is given); --name and --noname set it like a boolean.
TEST_F(FlagReset, AutoOpeningDirectionIsTriState) {
  ASSERT_TRUE(Parse({"recognize", "--opening_direction=0,-1,0"}).ok());
  absl::StatusOr<v1::RecognizeOptions> options = OptionsFromFlags();
  ASSERT_TRUE(options.ok()) << options.status();
  EXPECT_FALSE(options->has_auto_opening_direction());
  EXPECT_TRUE(options->has_opening_direction());

  absl::StatusOr<CommandLine> cl = Parse({"recognize", "--auto-opening-direction"});
  ASSERT_TRUE(cl.ok()) << cl.status();
  EXPECT_EQ(absl::GetFlag(FLAGS_auto_opening_direction), std::optional<bool>(true));
  EXPECT_THAT(cl->given_flags, ElementsAre(Pair("auto_opening_direction", "true")));

  cl = Parse({"recognize", "--noauto_opening_direction", "--opening_grid_lines", "100"});
  ASSERT_TRUE(cl.ok()) << cl.status();
  EXPECT_EQ(absl::GetFlag(FLAGS_auto_opening_direction), std::optional<bool>(false));
  // batch forwards what was given as --name=value; the forwarded form parses back.
  EXPECT_THAT(cl->given_flags, ElementsAre(Pair("auto_opening_direction", "false"),
                                           Pair("opening_grid_lines", "100")));
  options = OptionsFromFlags();
  ASSERT_TRUE(options.ok()) << options.status();
  ASSERT_TRUE(options->has_auto_opening_direction());
  EXPECT_FALSE(options->auto_opening_direction());
  EXPECT_EQ(options->opening_grid_lines(), 100);

  ASSERT_TRUE(Parse({"recognize", "--auto_opening_direction=true"}).ok());
  EXPECT_EQ(absl::GetFlag(FLAGS_auto_opening_direction), std::optional<bool>(true));
  EXPECT_THAT(std::string(Parse({"recognize", "--auto_opening_direction=maybe"}).status().message()),
              HasSubstr("bad value for --auto_opening_direction"));
  EXPECT_FALSE(Parse({"recognize", "--noauto_opening_direction=true"}).ok());

  ASSERT_TRUE(Parse({"recognize", "--opening_grid_lines=4"}).ok());
  EXPECT_THAT(std::string(OptionsFromFlags().status().message()),
              HasSubstr("opening_grid_lines = 4 is out of range"));
}

TEST(ExitCodes, EachStatusClassHasItsCode) {
  EXPECT_EQ(ExitCodeForStatus(absl::OkStatus()), kExitOk);
  EXPECT_EQ(ExitCodeForStatus(absl::NotFoundError("")), kExitFileUnreadable);
  EXPECT_EQ(ExitCodeForStatus(absl::PermissionDeniedError("")), kExitFileUnreadable);
  EXPECT_EQ(ExitCodeForStatus(absl::InvalidArgumentError("")), kExitBadInput);
  EXPECT_EQ(ExitCodeForStatus(absl::UnavailableError("")), kExitServerUnavailable);
  EXPECT_EQ(ExitCodeForStatus(absl::InternalError("")), kExitServerError);
  EXPECT_EQ(ExitCodeForStatus(absl::UnknownError("")), kExitServerError);
  EXPECT_EQ(ExitCodeForStatus(absl::DeadlineExceededError("")), kExitDeadline);
  EXPECT_EQ(ExitCodeForStatus(absl::ResourceExhaustedError("")), kExitResourceExhausted);
  EXPECT_EQ(ExitCodeForStatus(absl::CancelledError("")), kExitCancelled);
  for (int code = kExitOk; code <= kExitBatchFailures; ++code) {
    EXPECT_NE(ExitCodeName(code), "") << code;
  }
}

BatchItem Item(int exit_code) {
  BatchItem item;
  item.exit_code = exit_code;
  return item;
}

TEST(Batch, ExitRule) {
  EXPECT_EQ(BatchExitCode({Item(kExitOk), Item(kExitOk)}, false), kExitOk);
  EXPECT_EQ(BatchExitCode({Item(kExitOk), Item(kExitBadInput)}, false), kExitOk);
  EXPECT_EQ(BatchExitCode({Item(kExitOk), Item(kExitBadInput)}, true), kExitBatchFailures);
  EXPECT_EQ(BatchExitCode({Item(kExitBadInput), Item(kExitBadInput)}, false), kExitBadInput);
  EXPECT_EQ(BatchExitCode({Item(kExitBadInput), Item(kExitDeadline)}, false), kExitBatchFailures);
}

TEST(Batch, ExpandsDirectoriesToTheirStepFilesSorted) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("shellseg-cli-args-test-" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  for (const char* name : {"b.STP", "a.step", "notes.txt", "c.Step"}) {
    std::ofstream(dir / name) << "x";
  }
  std::filesystem::create_directories(dir / "sub.step");  // a directory, not a part
  absl::StatusOr<std::vector<std::string>> inputs =
      ExpandBatchInputs({dir.string(), "/named/explicitly.step"});
  ASSERT_TRUE(inputs.ok()) << inputs.status();
  EXPECT_THAT(*inputs, ElementsAre((dir / "a.step").string(), (dir / "b.STP").string(),
                                   (dir / "c.Step").string(), "/named/explicitly.step"));
  std::filesystem::remove_all(dir);
  EXPECT_FALSE(ExpandBatchInputs({}).ok());
}

}  // namespace
}  // namespace shellseg::cli
