// SPDX-License-Identifier: MIT
// `render --video`'s promises: ffmpeg gets a path it cannot misread, a failed or stalled ffmpeg
// leaves the old video and no temporary, and even SIGKILL leaves nothing beside the video.
#include "cli_support.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <csignal>
#include <cstdlib>
#include <fstream>

namespace illum {
namespace {

namespace fs = std::filesystem;

using test::contains;
using test::tinyRender;
const auto run = [](const std::vector<std::string>& arguments, const std::string& env = "") {
  return test::runBounded(arguments, env);
};

// A stand-in for ffmpeg: its behaviour is the first word of ILLUM_FAKE_FFMPEG.
fs::path fakeFfmpeg(const test::ScratchDir& scratch) {
  const fs::path bin = scratch / "bin";
  fs::create_directories(bin);
  std::ofstream(bin / "ffmpeg") << R"(#!/bin/sh
for last; do :; done
target=${last#file:}
case $ILLUM_FAKE_FFMPEG in
  trailer) cat >/dev/null; printf 'ftyp' >"$target"; echo "Error writing trailer: No space left on device" >&2; exit 0 ;;
  truncated) cat >/dev/null; printf '\000\000\000\020ftypisom\000\000\000\000\000\000\100\000mdat' >"$target"; exit 0 ;;
  stall) kill -TERM $PPID; exec sleep 600 ;;
  started) printf 'ftyp' >"$target"; : >"$ILLUM_FAKE_STARTED/started"; kill -KILL $PPID; cat >/dev/null ;;
  args) cat >/dev/null; printf '%s\n' "$@" >"$ILLUM_FAKE_ARGS"; exit 1 ;;
esac
)";
  fs::permissions(bin / "ffmpeg", fs::perms::owner_all);
  return bin;
}

TEST(DataSafety, AFailedVideoLeavesTheOldOneAndNoTemporary) {
  test::ScratchDir scratch;
  const fs::path bin = fakeFfmpeg(scratch);
  const fs::path video = scratch / "v.mp4";
  std::ofstream(video) << "the old video";
  for (const char* behaviour : {"trailer", "truncated"}) {
    const auto result =
        run(tinyRender({"--frames", "3", "--video", video.string()}),
            "ILLUM_FAKE_FFMPEG=" + std::string(behaviour) + " PATH=" + bin.string() + ":$PATH");
    EXPECT_EQ(result.exitCode, 3) << behaviour << "\n" << result.output;
    EXPECT_TRUE(contains(result.output, "no video was written")) << result.output;
    EXPECT_FALSE(contains(result.output, "wrote 3 frames")) << result.output;
    EXPECT_EQ(test::fileBytes(video), "the old video") << behaviour;
    EXPECT_EQ(test::entryCount(scratch.path()), 2u) << behaviour << ": a temporary was left";
  }
}

TEST(DataSafety, FfmpegGetsAPathItCannotMisread) {
  test::ScratchDir scratch;
  const fs::path bin = fakeFfmpeg(scratch);
  const fs::path args = scratch / "args.txt";
  const auto result = run(tinyRender({"--video", (scratch / "-y.mp4").string()}),
                          "ILLUM_FAKE_FFMPEG=args ILLUM_FAKE_ARGS=" + args.string() +
                              " PATH=" + bin.string() + ":$PATH");
  EXPECT_EQ(result.exitCode, 3) << result.output;
  const std::string given = test::fileBytes(args);
  const std::string last = given.substr(given.rfind('\n', given.size() - 2) + 1);
  // Its own descriptor of the unnamed file illum names once the MP4 is whole.
  EXPECT_EQ(last, "file:/proc/self/fd/3\n") << given;
}

TEST(DataSafety, AStalledFfmpegStopsOnSigterm) {
  test::ScratchDir scratch;
  const fs::path bin = fakeFfmpeg(scratch);
  // The stand-in stalls once it has sent illum SIGTERM, as a CI runner or a user's kill does:
  // illum stops while ffmpeg keeps stalling.
  const auto result =
      test::runCommand("timeout -s KILL 60 sh -c 'ILLUM_FAKE_FFMPEG=stall PATH=" + bin.string() +
                       ":$PATH \"" + test::executable().string() +
                       "\" render --size 256x256 --model phong --frames 400 --video \"" +
                       (scratch / "v.mp4").string() + "\"; echo \"exit $?\"'");
  EXPECT_TRUE(contains(result.output, "exit 143")) << result.output;
  EXPECT_TRUE(contains(result.output, "interrupted")) << result.output;
  EXPECT_EQ(test::entryCount(scratch.path()), 1u) << "a temporary or a video was left";
}

TEST(DataSafety, ASigkillDuringAVideoLeavesNothingBesideIt) {
  test::ScratchDir scratch;
  const fs::path bin = fakeFfmpeg(scratch);
  fs::create_directories(scratch / "out");
  fs::create_directories(scratch / "signal");
  // The stand-in writes part of the MP4, then kills illum, its parent.
  const auto result =
      run(tinyRender({"--frames", "400", "--video", (scratch / "out" / "v.mp4").string()}),
          "ILLUM_FAKE_FFMPEG=started ILLUM_FAKE_STARTED=" + (scratch / "signal").string() +
              " PATH=" + bin.string() + ":$PATH");
  EXPECT_EQ(result.exitCode, 128 + SIGKILL) << result.output;
  EXPECT_EQ(test::entryCount(scratch / "signal"), 1u) << "ffmpeg never started";
  EXPECT_EQ(test::entryCount(scratch / "out"), 0u) << "a temporary or a partial video was left";
}

TEST(DataSafety, RealVideoNamesThatLookLikeOptionsOrProtocols) {
  test::ScratchDir scratch;
  for (const char* name : {"-y.mp4", "10:30.mp4", "file:x.mp4"}) {
    const auto result = run(tinyRender({"--frames", "2", "--video", (scratch / name).string()}));
    if (contains(result.output, "not on PATH")) GTEST_SKIP() << "no ffmpeg";
    EXPECT_EQ(result.exitCode, 0) << name << "\n" << result.output;
    EXPECT_TRUE(fs::is_regular_file(scratch / name)) << name;
  }
  EXPECT_EQ(test::entryCount(scratch.path()), 3u) << "file:x.mp4 must not also write x.mp4";
}

}  // namespace
}  // namespace illum
