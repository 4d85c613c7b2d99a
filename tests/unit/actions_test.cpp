// SPDX-License-Identifier: MIT
// --actions without a window: parsed whole, every mistake named with its position, and the
// key table behind the key handler, the help and the README.
#include "viewer/actions.h"

#include "scene/default_scene.h"
#include "test_support.h"
#include "viewer/keys.h"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

namespace illum {
namespace {

std::string errorOf(const std::string& script) {
  auto parsed = parseActions(script);
  return parsed ? "" : parsed.error().line();
}

TEST(Actions, AWholeScriptParsesIntoItsActions) {
  auto parsed = parseActions(
      "key 2; wait 3; set k_specular 0.8; add-light; panel bar; tab lobe; probe 10 20; "
      "reload; save a.gltf; screenshot b.png; record c.mp4; record stop; auto 0.02; "
      "orbit-lights; report; quit;");
  ASSERT_TRUE(parsed) << parsed.error().line();
  ASSERT_EQ(parsed->size(), 16u);
  EXPECT_EQ((*parsed)[0].key->program, 1);
  EXPECT_EQ((*parsed)[1].count, 3);
  EXPECT_EQ((*parsed)[2].name, "k_specular");
  EXPECT_EQ((*parsed)[2].value, 0.8);
  EXPECT_EQ((*parsed)[6].count, 10);
  EXPECT_EQ((*parsed)[6].y, 20);
  EXPECT_FALSE((*parsed)[7].hasValue);
  EXPECT_EQ((*parsed)[8].name, "a.gltf");
  EXPECT_EQ((*parsed)[12].value, 0.02);
  EXPECT_EQ((*parsed)[15].verb, Action::Verb::Quit);
  EXPECT_EQ((*parsed)[15].position, 16);
}

// Short names: k_a, k_d, k_s, and n as the panel labels the shininess slider.
TEST(Actions, SetTakesTheShortNames) {
  for (const auto& [panel, name] :
       {std::pair{"n", "shininess"}, std::pair{"k_a", "k_ambient"}, std::pair{"K_D", "k_diffuse"},
        std::pair{"k_s", "k_specular"}}) {
    auto actions = parseActions(std::string("set ") + panel + " 8");
    ASSERT_TRUE(actions) << panel << ": " << actions.error().line();
    EXPECT_EQ(actions->front().name, name) << panel;
    EXPECT_EQ(actions->front().value, 8.0) << panel;
  }
  auto bad = parseActions("set m 8");
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().message.find("or k_a k_d k_s n"), std::string::npos) << bad.error().line();
}

TEST(Actions, KeyNamesAreCaseInsensitiveAndCtrlRExists) {
  for (const char* name : {"s", "S", "f12", "F12", "ctrl+r", "Ctrl+R", "CTRL+r"}) {
    auto parsed = parseActions(std::string("key ") + name);
    ASSERT_TRUE(parsed) << name << ": " << parsed.error().line();
    EXPECT_EQ((*parsed)[0].key, keyNamed(name)) << name;
  }
  EXPECT_EQ(keyNamed("ctrl+r")->command, KeyCommand::ReloadShaders);
  EXPECT_EQ(keyNamed("r")->command, KeyCommand::ResetCamera);
}

TEST(Actions, EveryMistakeIsABadOptionNamingItsPosition) {
  EXPECT_EQ(errorOf("key 1; dance"),
            "illum: error: --actions: action 2 ('dance'): unknown action (expected key, wait, set, "
            "add-light, panel, tab, probe, resize, reload, save, screenshot, record, auto, "
            "orbit-lights, light, camera, pane, report, quit)");
  EXPECT_NE(errorOf("wait 1; key Q").find("action 2 ('key Q'): unknown key 'Q' (expected 1,"),
            std::string::npos);
  EXPECT_TRUE(parseActions("wait 1000000")) << "the largest wait the help promises";
  EXPECT_NE(errorOf("wait 1000001").find("from 0 to 1000000"), std::string::npos);
  EXPECT_EQ(errorOf("wait x"),
            "illum: error: --actions: action 1 ('wait x'): expected a whole number of frames from "
            "0 to 1000000, got 'x'");
  EXPECT_EQ(errorOf("; ;set k_specular lots"),
            "illum: error: --actions: action 1 ('set k_specular lots'): expected a number, got "
            "'lots'");
  EXPECT_NE(errorOf("set k_specular nan").find("expected a number"), std::string::npos);
  EXPECT_NE(errorOf("set k_a 0x1").find("expected a number, got '0x1'"), std::string::npos);
  EXPECT_TRUE(parseActions("set k_a +0.5; set k_d 1e-1")) << "decimal forms people write";
  EXPECT_TRUE(parseActions("wait reload")) << "the wait for the shader folder's next reload";
  EXPECT_NE(errorOf("set colour 1").find("cannot set 'colour'"), std::string::npos);
  // The loader's range, so that what the viewer saves loads again.
  EXPECT_NE(errorOf("set k_diffuse -0.5").find("k_diffuse must be from 0 to 1e30"),
            std::string::npos);
  EXPECT_NE(errorOf("set shininess 1e31").find("shininess must be from 0 to 1e30"),
            std::string::npos);
  // What the GPU would read as 0, and the CPU reference not: refused (the loader raises it).
  EXPECT_NE(errorOf("set n 1e-40").find("shininess 1e-40 is below the smallest normal float"),
            std::string::npos);
  EXPECT_TRUE(parseActions("set n 0; set n 1.2e-38"));
  // The viewer's settings take their slider's range, and a switch 0 or 1: none is clamped.
  EXPECT_EQ(errorOf("set mesh 10"),
            "illum: error: --actions: action 1 ('set mesh 10'): mesh takes 0.3 to 4, got '10'");
  EXPECT_NE(errorOf("set heat 1000").find("heat takes 2.55 to 255"), std::string::npos);
  EXPECT_NE(errorOf("set exposure 20").find("exposure takes -8 to 8"), std::string::npos);
  EXPECT_NE(errorOf("set incidence 200").find("incidence takes 0 to 89"), std::string::npos);
  EXPECT_NE(errorOf("set outer-ring 0").find("outer-ring takes 0.1 to 1000"), std::string::npos);
  EXPECT_NE(errorOf("set ui-scale 5").find("ui-scale takes 0.5 to 3"), std::string::npos);
  EXPECT_NE(errorOf("set normalize 2").find("normalize is a switch: 0 or 1, got '2'"),
            std::string::npos);
  EXPECT_TRUE(parseActions("set across 1; set mesh 0.3; set heat 255; set exposure -8"));
  EXPECT_NE(errorOf("probe 1").find("action 1 ('probe 1'): expected probe X Y"), std::string::npos);
  EXPECT_NE(errorOf("probe -1 2").find("expected two whole numbers"), std::string::npos);
  EXPECT_NE(errorOf("quit now").find("expected quit"), std::string::npos);
  EXPECT_NE(errorOf("panel sideways").find("expected on, bar, off or float"), std::string::npos);
  EXPECT_NE(errorOf("tab nowhere").find("unknown tab 'nowhere'"), std::string::npos);
  EXPECT_NE(errorOf("auto 2").find("expected a fraction in (0, 1]"), std::string::npos);
  EXPECT_NE(errorOf("resize 12x9").find("expected WxH with each side from 64"), std::string::npos);
  // Control characters never reach the terminal, and an echoed word is cut short: the
  // actions fuzzer found a key name of 500 control bytes quoted whole.
  EXPECT_EQ(errorOf("da\x1bnce").find('\x1b'), std::string::npos);
  const std::string junk = errorOf("key " + std::string(5000, '\x19'));
  EXPECT_LT(junk.size(), 600u);
  EXPECT_EQ(junk.find('\x19'), std::string::npos);
}

TEST(Actions, LightsAndTheCameraAreScriptable) {
  auto actions = parseActions(
      "light 0 position 1 2.5 -3; light 1 color 1 0.5 0; light 2 intensity 0.3; light 0 off;"
      "camera orbit 30 -10; camera zoom 2; camera pan 0.1 0; camera reset;"
      "set mesh 2; set heat 64; set keep-within 1");
  ASSERT_TRUE(actions) << actions.error().line();
  ASSERT_EQ(actions->size(), 11u);
  EXPECT_EQ((*actions)[0].verb, Action::Verb::Light);
  EXPECT_EQ((*actions)[0].name, "position");
  EXPECT_EQ((*actions)[0].numbers, (std::vector<double>{1, 2.5, -3}));
  EXPECT_EQ((*actions)[1].name, "colour");  // either spelling
  EXPECT_EQ((*actions)[1].count, 1);
  EXPECT_EQ((*actions)[3].name, "off");
  EXPECT_EQ((*actions)[4].verb, Action::Verb::Camera);
  EXPECT_EQ((*actions)[4].numbers, (std::vector<double>{30, -10}));
  EXPECT_EQ((*actions)[7].name, "reset");
  EXPECT_EQ((*actions)[8].name, "mesh");
  EXPECT_NE(errorOf("light 0 position 1 2").find("position takes 3 number(s)"), std::string::npos);
  EXPECT_NE(errorOf("light 16 on").find("expected a light's number from 0 to 15, got '16'"),
            std::string::npos);
  EXPECT_NE(errorOf("light 0 colour -1 0 0").find("colour takes numbers from 0 to 1e30"),
            std::string::npos);
  EXPECT_NE(errorOf("light 0 position 1e19 0 0").find("within 1e18"), std::string::npos);
  EXPECT_NE(errorOf("light 0 spin").find("unknown light setting 'spin'"), std::string::npos);
  EXPECT_NE(errorOf("camera spin 3").find("unknown camera move 'spin'"), std::string::npos);
  EXPECT_NE(errorOf("camera zoom").find("zoom takes 1 number(s)"), std::string::npos);
  auto pane = parseActions("pane 2 program gouraud-blinn");
  ASSERT_TRUE(pane) << pane.error().line();
  EXPECT_EQ((*pane)[0].count, 2);
  EXPECT_EQ((*pane)[0].model, ShadingModel::GouraudBlinn);
  EXPECT_NE(errorOf("pane 3 program phong").find("expected a pane from 0 to 2, got '3'"),
            std::string::npos);
  EXPECT_NE(errorOf("pane 0 program toon").find("unknown program 'toon' (expected gouraud,"),
            std::string::npos);
}

// Added lights neither stack on one spot nor share a colour with the one before.
TEST(Actions, AddedLightsAreEachInAPlaceOfTheirOwn) {
  Scene scene = defaultScene();
  scene.lights.clear();
  const Bounds bounds = worldBounds(scene);
  const double size = glm::length(bounds.max - bounds.min);
  for (int k = 0; k < 6; ++k) scene.lights.push_back(addedLight(scene));
  for (std::size_t i = 0; i < scene.lights.size(); ++i) {
    EXPECT_GT(scene.lights[i].positionWorld.y, bounds.max.y) << i << " is not above the scene";
    for (std::size_t j = 0; j < i; ++j)
      EXPECT_GT(glm::length(scene.lights[i].positionWorld - scene.lights[j].positionWorld),
                0.2 * size)
          << i << " and " << j;
    if (i > 0) {
      EXPECT_NE(scene.lights[i].color, scene.lights[i - 1].color) << i;
    }
  }
}

TEST(Actions, TheHelpListsEveryActionAndEveryKey) {
  const std::string help = actionsHelpText() + keyHelpText();
  for (const char* verb : {"key NAME", "wait N", "set NAME", "add-light", "panel on", "tab NAME",
                           "probe X Y", "reload", "save", "screenshot", "record", "auto",
                           "orbit-lights", "light I", "camera", "report", "quit"})
    EXPECT_NE(help.find(verb), std::string::npos) << verb;
  for (const KeyBinding& binding : keyBindings())
    EXPECT_NE(help.find("  " + binding.name + " "), std::string::npos) << binding.name;
  for (const std::string& name : settableNames())
    EXPECT_NE(help.find(name), std::string::npos) << name;
}

TEST(Keys, TheReadmeShowsTheKeyTableAsTheViewerHasIt) {
  std::ifstream file(test::sourceDir() / "docs" / "lecture.md");
  const std::string readme{std::istreambuf_iterator<char>(file), {}};
  EXPECT_NE(readme.find(keyMarkdownTable()), std::string::npos)
      << "docs/lecture.md's key table differs from keys.cpp; it should read:\n"
      << keyMarkdownTable();
}

TEST(Keys, EveryChordHasOneBinding) {
  for (const KeyBinding& binding : keyBindings()) {
    EXPECT_EQ(keyFor(binding.chord), &binding) << binding.name;
    EXPECT_EQ(keyNamed(binding.name), &binding) << binding.name;
  }
}

}  // namespace
}  // namespace illum
