// SPDX-License-Identifier: MIT
#include "options.h"

#include <gtest/gtest.h>

namespace illum {
namespace {

Expected<CommandLine> parse(std::vector<std::string> arguments) {
  return parseCommandLine(arguments);
}

void expectBadOption(std::vector<std::string> arguments, const std::string& subject,
                     const std::string& messagePart) {
  auto result = parse(arguments);
  ASSERT_FALSE(result) << "accepted: " << ::testing::PrintToString(arguments);
  EXPECT_EQ(result.error().kind, ErrorKind::BadOption);
  EXPECT_EQ(result.error().subject, subject);
  EXPECT_NE(result.error().message.find(messagePart), std::string::npos) << result.error().line();
  EXPECT_EQ(exitCodeFor(result.error().kind), 2);
}

TEST(Options, NoArgumentsOpensTheViewerOnTheDefaultScene) {
  auto result = parse({});
  ASSERT_TRUE(result);
  EXPECT_EQ(result->command, CommandLine::Command::View);
  EXPECT_FALSE(result->view.scene);
}

TEST(Options, RenderDefaultsFollowTheDesign) {
  auto result = parse({"render"});
  ASSERT_TRUE(result);
  const RenderJob& job = result->render;
  EXPECT_EQ(job.models.size(), kPrograms.size());
  EXPECT_EQ(job.width, 1280);
  EXPECT_EQ(job.height, 720);
  EXPECT_EQ(job.frames, 1);
  EXPECT_EQ(job.out, "out");
  EXPECT_EQ(job.backend, Backend::Auto);
  EXPECT_FALSE(job.srgb);
  EXPECT_TRUE(job.scenes.empty());
}

TEST(Options, RenderTakesEveryOptionInBothSpellings) {
  auto result = parse({"render", "scene.gltf", "--model", "gouraud-blinn", "--size=640x360",
                       "--frames", "12", "--out=frames", "--backend", "osmesa", "--srgb"});
  ASSERT_TRUE(result) << result.error().line();
  const RenderJob& job = result->render;
  EXPECT_EQ(job.scenes, std::vector<std::filesystem::path>{"scene.gltf"});
  ASSERT_EQ(job.models.size(), 1u);
  EXPECT_EQ(job.models[0], ShadingModel::GouraudBlinn);
  EXPECT_EQ(job.width, 640);
  EXPECT_EQ(job.height, 360);
  EXPECT_EQ(job.frames, 12);
  EXPECT_EQ(job.out, "frames");
  EXPECT_EQ(job.backend, Backend::OsMesa);
  EXPECT_TRUE(job.srgb);
}

TEST(Options, BadRenderOptionsNameTheOption) {
  expectBadOption({"render", "--model", "toon"}, "--model", "unknown model 'toon'");
  expectBadOption({"render", "--backend", "vulkan"}, "--backend", "unknown backend 'vulkan'");
  expectBadOption({"render", "--size", "0x5"}, "--size", "got '0x5'");
  expectBadOption({"render", "--size", "640"}, "--size", "expected WxH");
  expectBadOption({"render", "--size", "640x360x2"}, "--size", "expected WxH");
  expectBadOption({"render", "--size", "20000x10"}, "--size", "16384");
  expectBadOption({"render", "--size", "-4x4"}, "--size", "expected WxH");
  expectBadOption({"render", "--frames", "0"}, "--frames", "got '0'");
  expectBadOption({"render", "--frames", "2.5"}, "--frames", "got '2.5'");
  // strtod reads these; a person writing a threshold does not mean them.
  expectBadOption({"render", "--check", "g", "--max=0x10"}, "--max", "got '0x10'");
  expectBadOption({"render", "--check", "g", "--mean", " 1"}, "--mean", "got ' 1'");
  expectBadOption({"render", "--max-error", "0x0.1"}, "--max-error", "got '0x0.1'");
  expectBadOption({"render", "--frames"}, "--frames", "needs a value");
  expectBadOption({"render", "--srgb=yes"}, "--srgb", "takes no value");
  expectBadOption({"render", "--fast"}, "--fast", "unknown option");
  expectBadOption({"view", "a.gltf", "b.gltf"}, "b.gltf", "only one scene");
}

TEST(Options, BadCommandsAndFlags) {
  expectBadOption({"paint"}, "paint", "unknown command");
  expectBadOption({"--fast"}, "--fast", "unknown option for 'illum view'");
  expectBadOption({"view", "--model", "phong"}, "--model", "unknown option");
  expectBadOption({"view", "--exit-after-frames", "0"}, "--exit-after-frames", "got '0'");
}

TEST(Options, ExportShaders) {
  auto result = parse({"export-shaders", "--target", "es300", "--out", "glsl", "--lights", "2"});
  ASSERT_TRUE(result) << result.error().line();
  EXPECT_EQ(result->command, CommandLine::Command::ExportShaders);
  EXPECT_EQ(result->exportShaders.target, GlslTarget::Es300);
  EXPECT_EQ(result->exportShaders.out, "glsl");
  EXPECT_EQ(result->exportShaders.lightCount, 2);
  expectBadOption({"export-shaders", "--target", "hlsl"}, "--target", "unknown target 'hlsl'");
  auto library = parse({"export-shaders", "--target", "three", "--part", "library"});
  ASSERT_TRUE(library) << library.error().line();
  EXPECT_EQ(library->exportShaders.target, GlslTarget::Three);
  EXPECT_EQ(library->exportShaders.part, ExportPart::Library);
  auto vulkan = parse({"export-shaders", "--target=vulkan", "--part=programs"});
  ASSERT_TRUE(vulkan) << vulkan.error().line();
  EXPECT_EQ(vulkan->exportShaders.target, GlslTarget::Vulkan);
  EXPECT_EQ(vulkan->exportShaders.part, ExportPart::Programs);
  expectBadOption({"export-shaders", "--part", "lobes"}, "--part", "unknown part 'lobes'");
  expectBadOption({"export-shaders", "--lights", "17"}, "--lights", "got '17'");
  expectBadOption({"export-shaders", "scene.gltf"}, "scene.gltf", "unexpected argument");
}

TEST(Options, ViewTakesItsOptionsWithOrWithoutTheWord) {
  auto result = parse({"--size", "800x600", "--no-panel", "--actions", "key 2; quit"});
  ASSERT_TRUE(result) << result.error().line();
  EXPECT_EQ(result->command, CommandLine::Command::View);
  EXPECT_EQ(result->view.viewer.width, 800);
  EXPECT_FALSE(result->view.viewer.showPanel);
  ASSERT_EQ(result->view.viewer.actions.size(), 2u);  // parsed before any window opens
  EXPECT_EQ(result->view.viewer.actions[1].verb, Action::Verb::Quit);
  result = parse({"scene.gltf", "--screenshot", "a.png"});
  ASSERT_TRUE(result) << result.error().line();
  EXPECT_EQ(*result->view.scene, "scene.gltf");
  EXPECT_EQ(*result->view.viewer.screenshot, "a.png");
  EXPECT_EQ(result->view.viewer.exitAfterFrames, 3);
}

TEST(Options, ABadActionOrUiScaleIsABadOptionBeforeTheWindow) {
  expectBadOption({"view", "--actions", "key 1; key Q"}, "--actions",
                  "action 2 ('key Q'): unknown key 'Q'");
  expectBadOption({"--ui-scale", "9"}, "--ui-scale", "expected a scale from 0.5 to 3, got '9'");
  auto result = parse({"--ui-scale", "1.25"});
  ASSERT_TRUE(result) << result.error().line();
  EXPECT_EQ(result->view.viewer.uiScale, 1.25f);
}

TEST(Options, RenderTakesAVideoFile) {
  auto result = parse({"render", "--frames", "8", "--video", "orbit.mp4"});
  ASSERT_TRUE(result) << result.error().line();
  EXPECT_EQ(*result->render.video, "orbit.mp4");
  expectBadOption({"render", "--video", "orbit.avi"}, "--video", "ending in .mp4");
  // One MP4 is one scene's frames, 8-bit and unchecked.
  expectBadOption({"render", "a.gltf", "b.gltf", "--video", "orbit.mp4"}, "--video",
                  "writes one scene's frames");
  expectBadOption({"render", "--format", "png16", "--video", "orbit.mp4"}, "--video",
                  "encodes 8-bit frames");
  expectBadOption({"render", "--check", "goldens", "--video", "orbit.mp4"}, "--video",
                  "cannot be checked against goldens");
}

TEST(Options, HelpAndVersion) {
  EXPECT_EQ(parse({"--help"})->command, CommandLine::Command::Help);
  EXPECT_EQ(parse({"--help"})->helpTopic, CommandLine::Command::Help);
  EXPECT_EQ(parse({"render", "-h"})->command, CommandLine::Command::Help);
  // Each command's --help is its own.
  for (const auto& [word, command] : {std::pair{"view", CommandLine::Command::View},
                                      {"render", CommandLine::Command::Render},
                                      {"export-shaders", CommandLine::Command::ExportShaders},
                                      {"bench", CommandLine::Command::Bench},
                                      {"compare", CommandLine::Command::Compare}}) {
    auto result = parse({word, "--help"});
    ASSERT_TRUE(result) << word;
    EXPECT_EQ(result->helpTopic, command) << word;
    EXPECT_NE(usageFor(command), usageFor(CommandLine::Command::Help)) << word;
  }
  EXPECT_NE(usageFor(CommandLine::Command::View).find("Ctrl+R"), std::string::npos);
  EXPECT_NE(usageFor(CommandLine::Command::View).find("orbit-lights"), std::string::npos);
  EXPECT_NE(usageFor(CommandLine::Command::Render).find("--video"), std::string::npos);
  EXPECT_EQ(parse({"--version"})->command, CommandLine::Command::Version);
}

}  // namespace
}  // namespace illum
