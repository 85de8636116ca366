// gsbump app: the interactive demo (`gsbump demo`); the view options it shares with
// `gsbump render` are app/view_options.h.
//
// The demo renders every frame with the same Renderer as `gsbump render` into its
// RGBA32F target, so its screenshot is the headless render of the same view; the
// window (src/platform/glfw_window.h) only shows that image and a text overlay.
//
// Every control is a handler on DemoState (demoKey, demoDrag, demoScroll). The window's
// callbacks call them, and so does `--script "TOKENS"`, one token per frame, so a test
// drives every control through the code a person's input takes.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include <gsbump/core/image.h>
#include <gsbump/core/path.h>
#include <gsbump/core/status.h>
#include "app/args.h"
#include "app/view_options.h"
#include "scene/scene.h"

namespace gsb {

class Renderer;
class DebugViews;

// ------------------------------------------------------------------ demo state and controls

enum class DemoView { kShaded, kNormalMap, kFrames, kHandedness, kDifference, kFallback };
constexpr int kDemoViewCount = 6;
std::string_view demoViewName(DemoView v);  // shaded, normal-map, frames, handedness, difference, fallback
std::optional<DemoView> parseDemoView(std::string_view name);

// Where the bump map comes from: the scene's own maps, the stucco or brick height map on
// every material, or the file given with --normal-map / --height-map.
enum class BumpChoice { kScene, kStucco, kBrick, kFile };
std::string_view bumpName(BumpChoice b);

struct DemoState {
  std::string scene = "torus";
  Path path = Path::kGs;
  Path diffPath = Path::kCpu;  // the second path of the difference view
  BumpChoice bump = BumpChoice::kScene;
  std::optional<float> strength;  // height-map relief in texels; unset: the scene's default
  DemoView view = DemoView::kShaded;
  ViewOptions view3d;  // camera and light; unset: the scene's
  bool help = false, overlay = true, quit = false;
  // Filled in by whoever builds the scene (the handlers need them to start an orbit).
  bool fileBump = false;     // a --normal-map / --height-map was given
  bool hasMesh = false;      // a --mesh FILE was given: scene "mesh" joins the cycle
  bool hasAnalytic = false;  // the current scene has an analytic frame
  Camera baseCamera{};
  glm::vec3 baseLight{0.0f};
  // A --mesh file's animation (io/pose.h): the time shown, whether it plays (Space), and
  // the animation's first and last key; `animated` false: there is none.
  bool animated = false, playing = false;
  double time = 0, animStart = 0, animEnd = 0;
};

// The demo's step of an animation per frame while it plays (frames, not wall time, so a
// scripted run shows the same poses on any machine), and per scrub key (, and .).
constexpr double kDemoFrameSeconds = 1.0 / 30.0;
double demoScrubStep(const DemoState& s);
// One frame on: the next time, wrapping from the last key to the first.
void advanceAnimation(DemoState& s);

// The scene a state shows: built with its bump map and strength, its camera and light.
// `fileOptions` carries --tess, --mesh and the loaded --normal-map / --height-map.
Result<Scene> buildDemoScene(const DemoState& state, const SceneOptions& fileOptions);
// Keeps the derived fields of `state` (base camera, light, hasAnalytic, a path the
// scene can run) in line with a freshly built scene, built without the state's camera
// and light overrides (state.view3d cleared).
void syncWithScene(DemoState& state, const Scene& scene);

// Handlers. Keys are GLFW key codes (ASCII for letters, digits, punctuation; WindowKey
// for the others), mods WindowMod bits. demoKey returns false for an unbound key.
bool demoKey(DemoState& s, int key, int mods);
void demoDrag(DemoState& s, double dx, double dy, int button, int mods);
void demoScroll(DemoState& s, double dy);
std::vector<std::string> demoHelpLines();

// One scripted input: "S", "shift+P", "]", "left", "drag:DX,DY" (left button: orbit),
// "ctrl+drag:DX,DY" or "rdrag:DX,DY" (light), "scroll:N". Tokens are separated by spaces.
struct ScriptStep {
  std::string text;
  enum Kind { kKey, kDrag, kScroll } kind = kKey;
  int key = 0, mods = 0, button = 0;
  double dx = 0, dy = 0;
};
Result<std::vector<ScriptStep>> parseScript(const std::string& text);  // kUsage naming the bad token
void applyStep(DemoState& s, const ScriptStep& step);

// One rendered view of the demo (also what `gsbump study` writes): the image and a note
// for the overlay ("difference gs-kilgard - cpu: max 2.83e-02 (scale ...)").
struct DemoImage {
  ImageF image;
  std::string note;
};
Result<DemoImage> renderDemoView(Renderer& renderer, DebugViews& debug, const Scene& scene, DemoView view, Path path, Path diffPath,
                                 int width, int height);

// `gsbump demo`: exit 0, 2 on bad options, 3 without a display, 1 on GL failures.
int runDemo(const Args& args);

}  // namespace gsb
