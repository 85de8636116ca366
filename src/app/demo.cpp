#include "app/demo.h"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>

#include <gsbump/core/height_map.h>
#include <gsbump/io/pose.h>
#include "app/png_io.h"
#include "app/scene_options.h"
#include "app/session.h"
#include "check/comparison.h"
#include "platform/glfw_window.h"
#include "render/debug_views.h"
#include "render/renderer.h"
#include "scene/mesh_scene.h"
#include "verify/error_budget.h"
#include "verify/image_compare.h"
#include "verify/reference_shading.h"

namespace gsb {

// ------------------------------------------------------------------ names

std::string_view demoViewName(DemoView v) {
  switch (v) {
    case DemoView::kShaded: return "shaded";
    case DemoView::kNormalMap: return "normal-map";
    case DemoView::kFrames: return "frames";
    case DemoView::kHandedness: return "handedness";
    case DemoView::kDifference: return "difference";
    case DemoView::kFallback: return "fallback";
  }
  return "?";
}

std::optional<DemoView> parseDemoView(std::string_view name) {
  for (int i = 0; i < kDemoViewCount; ++i)
    if (demoViewName(DemoView(i)) == name) return DemoView(i);
  return std::nullopt;
}

std::string_view bumpName(BumpChoice b) {
  switch (b) {
    case BumpChoice::kScene: return "scene";
    case BumpChoice::kStucco: return "stucco";
    case BumpChoice::kBrick: return "brick";
    case BumpChoice::kFile: return "file";
  }
  return "?";
}

// ------------------------------------------------------------------ scene of a state

namespace {

constexpr int kBumpSize = 256;        // the built-in maps' size (src/scene/scene.cpp)
constexpr float kBrickRelief = 4.0f;  // the scenes' default strengths (src/scene/scene.cpp)
constexpr float kStuccoRelief = 24.0f;

float defaultStrength(BumpChoice b) { return b == BumpChoice::kStucco ? kStuccoRelief : kBrickRelief; }

}  // namespace

Result<Scene> buildDemoScene(const DemoState& st, const SceneOptions& fileOptions) {
  SceneOptions o;
  const bool mesh = st.scene == "mesh";
  if (!mesh) o.tess = fileOptions.tess;  // a file's mesh takes no tessellation
  if (mesh) o.meshFile = fileOptions.meshFile, o.strict = fileOptions.strict, o.meshAsset = fileOptions.meshAsset;
  if (mesh && st.animated) o.time = st.time, o.animation = fileOptions.animation;
  o.bumpStrength = st.strength;
  switch (st.bump) {
    case BumpChoice::kScene: break;
    case BumpChoice::kStucco:
      o.heightMap = std::make_shared<const ImageF>(makeStuccoHeight(kBumpSize));
      o.bumpStrength = st.strength.value_or(kStuccoRelief);
      break;
    case BumpChoice::kBrick: o.heightMap = std::make_shared<const ImageF>(makeBrickHeight(kBumpSize)); break;
    case BumpChoice::kFile:
      o.heightMap = fileOptions.heightMap;
      o.normalMap = fileOptions.normalMap;
      break;
  }
  auto built = io::buildSceneOrMesh(st.scene, o);
  if (!built.isOk()) return built.status();
  Scene s = std::move(built.value().scene);
  applyView(s, st.view3d);
  return s;
}

void syncWithScene(DemoState& st, const Scene& scene) {
  st.hasAnalytic = pathAvailable(scene, Path::kAnalytic).isOk();
  if (!pathAvailable(scene, st.path)) st.path = Path::kGs;
  if (!pathAvailable(scene, st.diffPath)) st.diffPath = Path::kCpu;
  st.baseCamera = scene.camera;
  st.baseLight = scene.lights.empty() ? glm::vec3(0) : scene.lights[0].position;
}

// ------------------------------------------------------------------ controls

namespace {

template <class T>
T cycle(T v, int count, int step) {
  return T(((int(v) + step) % count + count) % count);
}

Path nextPath(Path p, int step, bool analytic) {
  const auto all = allPaths();
  const int n = int(all.size());
  int i = int(std::find(all.begin(), all.end(), p) - all.begin());
  do i = ((i + step) % n + n) % n;
  while (!(method(all[std::size_t(i)]).available & kInDemo) || ((method(all[std::size_t(i)]).needs & kNeedsAnalyticSurface) && !analytic));
  return all[std::size_t(i)];
}

Orbit& orbitOf(DemoState& s) {
  if (!s.view3d.orbit) s.view3d.orbit = defaultOrbit(s.baseCamera);
  return *s.view3d.orbit;
}

glm::vec3& lightOf(DemoState& s) {
  if (!s.view3d.light) s.view3d.light = s.baseLight;
  return *s.view3d.light;
}

// Camera right and up for moving the light in the view plane.
void viewAxes(DemoState& s, glm::vec3& right, glm::vec3& up) {
  const Camera c = s.view3d.orbit ? orbitCamera(s.baseCamera, *s.view3d.orbit) : s.baseCamera;
  const glm::vec3 f = glm::normalize(c.target - c.eye);
  right = glm::normalize(glm::cross(f, c.up));
  up = glm::cross(right, f);
}

float sceneScale(DemoState& s) { return glm::length(s.baseCamera.eye - s.baseCamera.target); }

void zoom(DemoState& s, float factor) {
  Orbit& o = orbitOf(s);
  const float d0 = sceneScale(s);
  o.distance = std::clamp(o.distance * factor, 0.2f * d0, 5.0f * d0);
}

void changeStrength(DemoState& s, float factor) { s.strength = s.strength.value_or(defaultStrength(s.bump)) * factor; }

}  // namespace

bool demoKey(DemoState& s, int key, int mods) {
  const bool shift = (mods & kModShift) != 0;
  const int step = shift ? -1 : 1;
  std::vector<std::string> names;
  for (const SceneInfo& i : sceneCatalog()) names.push_back(i.name);
  if (s.hasMesh) names.push_back("mesh");
  const auto sceneIndex = [&] {
    for (std::size_t i = 0; i < names.size(); ++i)
      if (s.scene == names[i]) return int(i);
    return 0;
  };
  switch (key) {
    case 'H': s.help = !s.help; return true;
    case 'T': s.overlay = !s.overlay; return true;
    case 'Q':
    case kKeyEscape: s.quit = true; return true;
    case 'S': {
      const int n = int(names.size());
      s.scene = names[std::size_t(((sceneIndex() + step) % n + n) % n)];
      s.view3d = {};  // a new scene starts from its own camera and light
      s.strength.reset();
      return true;
    }
    case 'P': s.path = nextPath(s.path, step, s.hasAnalytic); return true;
    case 'C': s.diffPath = nextPath(s.diffPath, step, s.hasAnalytic); return true;
    case 'B': {
      BumpChoice b = s.bump;
      do b = cycle(b, 4, step);
      while (b == BumpChoice::kFile && !s.fileBump);
      s.bump = b;
      s.strength.reset();
      return true;
    }
    case ']': changeStrength(s, 1.25f); return true;
    case '[': changeStrength(s, 0.8f); return true;
    case 'V': s.view = cycle(s.view, kDemoViewCount, step); return true;
    case '1':
    case '2':
    case '3':
    case '4':
    case '5':
    case '6': s.view = DemoView(key - '1'); return true;
    case kKeyLeft: orbitOf(s).yawDeg -= 10.0f; return true;
    case kKeyRight: orbitOf(s).yawDeg += 10.0f; return true;
    case kKeyUp: {
      Orbit& o = orbitOf(s);
      o.pitchDeg = std::min(o.pitchDeg + 10.0f, kMaxPitchDeg);
      return true;
    }
    case kKeyDown: {
      Orbit& o = orbitOf(s);
      o.pitchDeg = std::max(o.pitchDeg - 10.0f, -kMaxPitchDeg);
      return true;
    }
    case '=':
    case kKeyPageUp:
    case kKeyKeypadAdd: zoom(s, 0.85f); return true;
    case '-':
    case kKeyPageDown:
    case kKeyKeypadSubtract: zoom(s, 1.0f / 0.85f); return true;
    case 'J':
    case 'L':
    case 'I':
    case 'K':
    case 'U':
    case 'O': {
      const float d = 0.1f * sceneScale(s);
      glm::vec3& l = lightOf(s);
      if (key == 'J') l.x -= d;
      if (key == 'L') l.x += d;
      if (key == 'I') l.y += d;
      if (key == 'K') l.y -= d;
      if (key == 'U') l.z -= d;
      if (key == 'O') l.z += d;
      return true;
    }
    case 'R': s.view3d = {}; return true;
    case ' ':
      if (!s.animated) return true;
      s.playing = !s.playing;
      return true;
    case ',':
    case '.':
      if (!s.animated) return true;
      s.playing = false;
      s.time = std::clamp(s.time + (key == '.' ? 1 : -1) * demoScrubStep(s), s.animStart, s.animEnd);
      return true;
    default: return false;
  }
}

void demoDrag(DemoState& s, double dx, double dy, int button, int mods) {
  if (button == kButtonRight || (mods & kModControl)) {
    // The light moves in the view plane, 0.5% of the camera distance per pixel.
    glm::vec3 right, up;
    viewAxes(s, right, up);
    const float k = 0.005f * sceneScale(s);
    lightOf(s) += k * (float(dx) * right - float(dy) * up);
    return;
  }
  Orbit& o = orbitOf(s);
  o.yawDeg -= 0.4f * float(dx);
  o.pitchDeg = std::clamp(o.pitchDeg + 0.4f * float(dy), -kMaxPitchDeg, kMaxPitchDeg);
}

void demoScroll(DemoState& s, double dy) { zoom(s, std::pow(0.9f, float(dy))); }

double demoScrubStep(const DemoState& s) { return s.animEnd > s.animStart ? (s.animEnd - s.animStart) / 24.0 : kDemoFrameSeconds; }

void advanceAnimation(DemoState& s) {
  if (!s.animated || !s.playing) return;
  s.time += kDemoFrameSeconds;
  if (s.time > s.animEnd + 1e-9) s.time = s.animStart;
}

std::vector<std::string> demoHelpLines() {
  return {
      "keys:",
      " S / shift+S   next / previous scene",
      " P / shift+P   next / previous path",
      " C             next path of the difference view",
      " B             bump map: scene, stucco, brick, file",
      " [ ]           bump strength / 1.25, * 1.25",
      " V, 1-6        view: shaded, normal-map, frames,",
      "               handedness, difference, fallback",
      " drag, arrows  orbit;  scroll, = -  zoom",
      " ctrl+drag, right drag, J L I K U O  move the light",
      " Space         play / pause a --mesh file's animation",
      " , .           scrub it back / forward (1/24 of it)",
      " R reset view   T overlay   H help   Q quit",
  };
}

// ------------------------------------------------------------------ scripts

Result<std::vector<ScriptStep>> parseScript(const std::string& text) {
  std::vector<ScriptStep> steps;
  std::size_t i = 0;
  while (i < text.size()) {
    if (text[i] == ' ') {
      ++i;
      continue;
    }
    const std::size_t end = std::min(text.find(' ', i), text.size());
    ScriptStep st;
    st.text = text.substr(i, end - i);
    i = end;
    std::string t = st.text;
    const auto bad = [&](const std::string& why) { return makeError(ErrorCode::kUsage, "--script: token '" + st.text + "' " + why); };
    for (;;) {
      if (t.rfind("shift+", 0) == 0 && t.size() > 6) st.mods |= kModShift, t = t.substr(6);
      else if (t.rfind("ctrl+", 0) == 0 && t.size() > 5) st.mods |= kModControl, t = t.substr(5);
      else break;
    }
    const auto numbers = [&](const std::string& s, int want, double out[2]) {
      std::size_t at = 0;
      for (int k = 0; k < want; ++k) {
        const std::size_t e = k + 1 < want ? s.find(',', at) : s.size();
        if (e == std::string::npos) return false;
        auto [p, ec] = std::from_chars(s.data() + at, s.data() + e, out[k]);
        if (ec != std::errc() || p != s.data() + e || e == at || !std::isfinite(out[k])) return false;
        at = e + 1;
      }
      return true;
    };
    double v[2] = {0, 0};
    if (t.rfind("drag:", 0) == 0 || t.rfind("rdrag:", 0) == 0) {
      const bool right = t[0] == 'r';
      if (!numbers(t.substr(right ? 6 : 5), 2, v)) return bad("is malformed (expected drag:DX,DY)");
      st.kind = ScriptStep::kDrag, st.button = right ? kButtonRight : kButtonLeft, st.dx = v[0], st.dy = v[1];
    } else if (t.rfind("scroll:", 0) == 0) {
      if (!numbers(t.substr(7), 1, v)) return bad("is malformed (expected scroll:N)");
      st.kind = ScriptStep::kScroll, st.dy = v[0];
    } else if (t == "space") {
      st.key = ' ';
    } else if (t == "left" || t == "right" || t == "up" || t == "down" || t == "esc" || t == "pageup" || t == "pagedown") {
      st.key = t == "left"     ? kKeyLeft
               : t == "right"  ? kKeyRight
               : t == "up"     ? kKeyUp
               : t == "down"   ? kKeyDown
               : t == "esc"    ? kKeyEscape
               : t == "pageup" ? kKeyPageUp
                               : kKeyPageDown;
    } else if (t.size() == 1 && t[0] > ' ' && t[0] <= '~') {
      st.key = (t[0] >= 'a' && t[0] <= 'z') ? t[0] - 'a' + 'A' : t[0];
      DemoState probe;
      if (!demoKey(probe, st.key, st.mods)) return bad("is not a bound key (H shows the keys)");
    } else {
      return bad("is not a key, drag:DX,DY, rdrag:DX,DY or scroll:N");
    }
    steps.push_back(st);
  }
  if (steps.empty()) return makeError(ErrorCode::kUsage, "--script: no tokens");
  return steps;
}

void applyStep(DemoState& s, const ScriptStep& st) {
  switch (st.kind) {
    case ScriptStep::kKey: demoKey(s, st.key, st.mods); break;
    case ScriptStep::kDrag: demoDrag(s, st.dx, st.dy, st.button, st.mods); break;
    case ScriptStep::kScroll: demoScroll(s, st.dy); break;
  }
}

// ------------------------------------------------------------------ rendering a view

namespace {

std::string sci(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2e", v);
  return b;
}

}  // namespace

Result<DemoImage> renderDemoView(Renderer& renderer, DebugViews& debug, const Scene& scene, DemoView view, Path path, Path diffPath,
                                 int width, int height) {
  DemoImage out;
  const bool debugView = view == DemoView::kNormalMap || view == DemoView::kHandedness || view == DemoView::kFrames ||
                         view == DemoView::kFallback;
  if (debugView && !method(path).frameShownAs) {  // said on the overlay, never another method's frame
    auto img = renderer.render(scene, path, width, height);
    if (!img.isOk()) return img.status();
    out.image = std::move(img.value());
    out.note = noFrameView(path) + "; the shaded image instead";
    return out;
  }
  switch (view) {
    case DemoView::kShaded: {
      auto img = renderer.render(scene, path, width, height);
      if (!img.isOk()) return img.status();
      out.image = std::move(img.value());
      return out;
    }
    case DemoView::kNormalMap:
    case DemoView::kHandedness:
    case DemoView::kFrames: {
      const DebugView dv = view == DemoView::kNormalMap    ? DebugView::kNormalMap
                           : view == DemoView::kHandedness ? DebugView::kHandedness
                                                           : DebugView::kTangentFrames;
      auto img = debug.render(scene, dv, path, width, height);
      if (!img.isOk()) return img.status();
      out.image = std::move(img.value());
      out.note = "the " + std::string(pathName(*method(path).frameShownAs)) + " frame from the geometry stage";
      if (view == DemoView::kFrames) out.note += "; T red, B green, N blue";
      if (view == DemoView::kHandedness) out.note += "; green w=+1, red w=-1";
      return out;
    }
    case DemoView::kDifference: {
      auto a = renderer.render(scene, path, width, height);
      if (!a.isOk()) return a.status();
      auto b = renderer.render(scene, diffPath, width, height);
      if (!b.isOk()) return b.status();
      const double tol = sceneBudget(scene).channelTolerance;
      const DiffStats d = compareImages(a.value(), b.value(), tol);
      const double maxRgb = std::max({d.maxAbs[0], d.maxAbs[1], d.maxAbs[2]});
      // Scaled to the larger of the largest difference and the tolerance: a pair within
      // the tolerance stays dark, a pair that differs shows its pattern.
      const double scale = std::max(maxRgb, tol);
      std::vector<glm::dvec4> ref(a->data.size() / 4);
      for (std::size_t p = 0; p < ref.size(); ++p)
        ref[p] = glm::dvec4(b->data[4 * p], b->data[4 * p + 1], b->data[4 * p + 2], b->data[4 * p + 3]);
      out.image = heatMap(a.value(), ref, std::vector<double>(ref.size(), scale));
      out.note = "difference " + std::string(pathName(path)) + " - " + std::string(pathName(diffPath)) + ": max " + sci(maxRgb) +
                 ", tolerance " + sci(tol) + ", " + std::to_string(d.pixelsOverTolerance) + " px over";
      return out;
    }
    case DemoView::kFallback: {
      auto shaded = renderer.render(scene, path, width, height);
      if (!shaded.isOk()) return shaded.status();
      auto mask = debug.render(scene, DebugView::kFallbackMask, path, width, height);
      if (!mask.isOk()) return mask.status();
      FallbackOverlay o = fallbackOverlay(shaded.value(), mask.value());
      out.image = std::move(o.image);
      out.note = "fallback: " + std::to_string(o.flaggedPixels) + " px on flagged triangles, " + std::to_string(o.nonFinitePixels) +
                 " px NaN/Inf (magenta)";
      return out;
    }
  }
  return makeError(ErrorCode::kInternal, "unknown demo view");
}

// ------------------------------------------------------------------ the window loop

#ifdef GSBUMP_NO_DEMO
// Built with -DGSBUMP_BUILD_DEMO=OFF: no GLFW window, so no demo (study still works).
int runDemo(const Args&) { return fail(makeError(ErrorCode::kUsage, "this build has no demo (configured with -DGSBUMP_BUILD_DEMO=OFF)")); }
#else
namespace {

// The scene and its bump map: what a new camera and light are framed for.
std::string shotKey(const DemoState& s) {
  char b[64];
  std::snprintf(b, sizeof b, "|%d|%.9g|", int(s.bump), s.strength ? double(*s.strength) : -1.0);
  return s.scene + b;
}

// ... and the pose: what the scene is built for.
std::string sceneKey(const DemoState& s) {
  char b[32];
  std::snprintf(b, sizeof b, "%.9g|", s.animated ? s.time : -1.0);
  return shotKey(s) + b;
}

std::string viewKey(const DemoState& s) {
  char b[160];
  const Orbit o = s.view3d.orbit.value_or(Orbit{-999, -999, -999});
  const glm::vec3 l = s.view3d.light.value_or(glm::vec3(-999));
  std::snprintf(b, sizeof b, "%.9g,%.9g,%.9g|%.9g,%.9g,%.9g", o.yawDeg, o.pitchDeg, o.distance, l.x, l.y, l.z);
  return sceneKey(s) + b;
}

std::size_t changedPixels(const ImageF& a, const ImageF& b) {
  if (a.width != b.width || a.height != b.height) return std::size_t(std::max(a.width * a.height, b.width * b.height));
  std::size_t n = 0;
  for (std::size_t p = 0; p + 3 < a.data.size(); p += 4)
    if (a.data[p] != b.data[p] || a.data[p + 1] != b.data[p + 1] || a.data[p + 2] != b.data[p + 2]) ++n;
  return n;
}

std::string describeState(const DemoState& s) {
  char b[320];
  const Orbit o = s.view3d.orbit.value_or(defaultOrbit(s.baseCamera));
  const glm::vec3 l = s.view3d.light.value_or(s.baseLight);
  std::snprintf(b, sizeof b,
                "scene=%s path=%s diff=%s bump=%s strength=%s view=%s orbit=%.1f,%.1f,%.3f light=%.3f,%.3f,%.3f help=%d overlay=%d",
                s.scene.c_str(), std::string(pathName(s.path)).c_str(), std::string(pathName(s.diffPath)).c_str(),
                std::string(bumpName(s.bump)).c_str(), s.strength ? sci(*s.strength).c_str() : "default",
                std::string(demoViewName(s.view)).c_str(), o.yawDeg, o.pitchDeg, o.distance, l.x, l.y, l.z, int(s.help), int(s.overlay));
  if (!s.animated) return b;
  char t[64];
  std::snprintf(t, sizeof t, " t=%.3f%s", s.time, s.playing ? " playing" : "");
  return b + std::string(t);
}

// What `gsbump demo` was asked for. Every option is checked, and the first scene built,
// before a window opens: bad input is exit 2 with or without a display.
struct DemoRun {
  DemoState st;
  glm::ivec2 size{512, 512};
  int frames = 0;  // --frames N; 0: until the window closes or the script ends
  std::optional<std::string> shot, windowShot;
  std::vector<ScriptStep> script;
  SceneOptions fileOpts;
  bool verbose = false, debug = false;
};

Result<DemoRun> demoRunOf(const Args& a) {
  DemoRun d;
  DemoState& st = d.st;
  st.scene = a.get("scene").value_or("torus");
  if (auto p = a.get("path")) {
    const MethodLookup found = findMethod(*p, kInDemo, "--path");
    if (!found.path) return makeError(ErrorCode::kUsage, found.error);
    st.path = *found.path;
  }
  if (auto v = a.get("view")) {
    const auto parsed = parseDemoView(*v);
    if (!parsed)
      return makeError(ErrorCode::kUsage,
                       "--view: unknown view '" + *v + "' (known: shaded, normal-map, frames, handedness, difference, fallback)");
    st.view = *parsed;
  }
  auto size = sizeOf(a, {512, 512}, 4096);
  if (!size.isOk()) return size.status();
  d.size = size.value();
  if (auto f = a.get("frames")) {
    auto v = parseCount("frames", *f, 1000000);
    if (!v.isOk()) return v.status();
    d.frames = v.value();
  }
  d.shot = a.get("screenshot"), d.windowShot = a.get("window-shot");
  // The demo prints its status lines on stdout, so a PNG there would be mixed with them.
  for (const auto& o : {d.shot, d.windowShot})
    if (o && *o == "-") return makeError(ErrorCode::kUsage, "--screenshot/--window-shot: '-' (stdout) is for render --out only");
  if (d.shot)
    if (Status s = checkWritable(*d.shot); !s) return makeError(s.code, "--screenshot: " + s.message);
  if (d.windowShot)
    if (Status s = checkWritable(*d.windowShot); !s) return makeError(s.code, "--window-shot: " + s.message);
  if (auto sc = a.get("script")) {
    auto steps = parseScript(*sc);
    if (!steps.isOk()) return steps.status();
    d.script = std::move(steps.value());
  }
  if (auto b = a.get("bump-strength")) {
    auto v = parseFloat("bump-strength", *b);
    if (!v.isOk()) return v.status();
    if (v.value() < 0) return makeError(ErrorCode::kUsage, "--bump-strength: must be >= 0");
    st.strength = v.value();
  }
  auto view3d = viewOptionsOf(a);
  if (!view3d.isOk()) return view3d.status();
  st.view3d = view3d.value();
  auto fileOpts = sceneOptionsOf(a);  // --tess, --mesh, --normal-map, --height-map (the command table keeps the rest out)
  if (!fileOpts.isOk()) return fileOpts.status();
  d.fileOpts = std::move(fileOpts.value());
  st.fileBump = d.fileOpts.normalMap || d.fileOpts.heightMap;
  st.hasMesh = !d.fileOpts.meshFile.empty();
  if (st.hasMesh) st.scene = "mesh";
  if (st.fileBump) st.bump = BumpChoice::kFile;
  if (!st.hasMesh && (d.fileOpts.time || !d.fileOpts.animation.empty()))
    return makeError(ErrorCode::kUsage, std::string(d.fileOpts.time ? "--time" : "--animation") +
                                            " applies to a --mesh file with animations; the built-in scenes do not move");
  if (st.hasMesh) {
    // Loaded once: an animation is posed again from it at each frame.
    auto loaded = io::loadMesh(d.fileOpts.meshFile);
    if (!loaded.isOk()) return loaded.status();
    auto request = io::poseRequestOf(loaded.value(), d.fileOpts.animation, d.fileOpts.time);
    if (!request.isOk()) return request.status();
    if (!loaded->animations.empty()) {
      const int which = request->animation >= 0 ? request->animation : 0;
      const io::LoadedAnimation& an = loaded->animations[std::size_t(which)];
      st.animated = true;
      st.animStart = an.start, st.animEnd = an.end;
      st.time = request->animation >= 0 ? request->time : an.start;
      if (d.fileOpts.animation.empty()) d.fileOpts.animation = std::to_string(which);
    }
    d.fileOpts.meshAsset = std::make_shared<const io::LoadedAsset>(std::move(loaded.value()));
  }
  DemoState plain = st;
  plain.view3d = {};
  auto first = buildDemoScene(plain, d.fileOpts);
  if (!first.isOk()) return first.status();
  if (Status s = pathAvailable(first.value(), st.path); !s) return s;
  syncWithScene(st, first.value());
  d.verbose = a.has("verbose");
  d.debug = glDebugOf(a);
  return d;
}

// The frame loop's state: the window and renderer, the scene as last built, the live
// gs vs cpu difference, the last image shown and what the status lines last said.
struct DemoLoop {
  DemoLoop(DemoRun& d, GlfwWindow& w, Renderer& renderer) : run(d), win(w), r(renderer) {}
  DemoRun& run;
  GlfwWindow& win;
  Renderer& r;
  DebugViews debugViews;
  ScreenPresenter presenter;
  Scene scene, baseScene;
  std::string baseKey, baseShot, builtKey, liveKey;
  double liveMax = 0, liveTol = 0;
  PairJudgement livePixels;
  ImageF viewImage, previous;
  std::size_t previousOverlayLines = 0;
  std::chrono::steady_clock::time_point lastPrint = std::chrono::steady_clock::now() -
                                                    std::chrono::seconds(2);  // the first frame prints at once
  std::string lastStatus, lastLive;
  std::size_t scriptAt = 0;
  std::string shownKey;
  // Interactive use renders only when something changed (or the window was exposed) and
  // otherwise waits for input, waking once a second for --verbose; scripted runs and
  // --frames render every frame.
  bool interactive() const { return run.frames == 0 && run.script.empty(); }
};

// Prints "demo: LINE" at most once a second with --verbose.
void printEverySecond(DemoLoop& l, const std::string& line) {
  const auto now = std::chrono::steady_clock::now();
  if (l.run.verbose && std::chrono::duration<double>(now - l.lastPrint).count() >= 1.0) {
    std::printf("demo: %s\n", line.c_str());
    std::fflush(stdout);
    l.lastPrint = now;
  }
}

// Interactive only: true when nothing changed since the frame shown (after waiting up to
// a second for input) and the window stays open, so there is nothing to draw.
bool nothingChanged(DemoLoop& l, int frame) {
  if (!l.interactive() || l.run.st.playing) return false;
  const glm::ivec2 fb = l.win.framebufferSize();
  const std::string key = viewKey(l.run.st) + describeState(l.run.st) + std::to_string(fb.x) + "x" + std::to_string(fb.y);
  if (frame > 0 && key == l.shownKey && !l.win.takeDamage()) {
    l.win.waitEvents(1.0);
    printEverySecond(l, l.lastStatus + " | " + l.lastLive + " (idle)");
    if (!(l.win.shouldClose() || l.run.st.quit)) return true;
  }
  l.shownKey = key;
  return false;
}

// Rebuilds what the state changed: a new scene, bump map or strength is built once,
// without the camera and light overrides; a new camera or light only re-applies them.
Status updateScene(DemoLoop& l) {
  DemoState& st = l.run.st;
  if (sceneKey(st) != l.baseKey) {
    DemoState noView = st;
    noView.view3d = {};
    auto s = buildDemoScene(noView, l.run.fileOpts);
    if (!s.isOk()) return s.status();
    // A new time of the same animation keeps the camera and light it started with, so
    // the mesh moves in a still view (each pose alone would be framed to its own bounds).
    if (st.animated && shotKey(st) == l.baseShot) {
      s->camera = l.baseScene.camera;
      s->lights = l.baseScene.lights;
    }
    l.baseScene = std::move(s.value());
    syncWithScene(st, l.baseScene);
    l.baseKey = sceneKey(st);
    l.baseShot = shotKey(st);
  }
  if (viewKey(st) != l.builtKey) {
    l.scene = l.baseScene;
    applyView(l.scene, st.view3d);
    l.builtKey = viewKey(st);
  }
  return Status::ok();
}

// The live gs vs cpu difference, whenever the scene, camera, light or window size changed.
Status updateLiveDifference(DemoLoop& l, glm::ivec2 fb) {
  const std::string lk = l.builtKey + std::to_string(fb.x) + "x" + std::to_string(fb.y);
  if (lk == l.liveKey) return Status::ok();
  auto g = l.r.render(l.scene, Path::kGs, fb.x, fb.y);
  auto c = l.r.render(l.scene, Path::kCpu, fb.x, fb.y);
  if (!g.isOk()) return g.status();
  if (!c.isOk()) return c.status();
  l.liveTol = sceneBudget(l.scene).channelTolerance;
  const DiffStats d = compareImages(g.value(), c.value(), l.liveTol);
  l.liveMax = std::max({d.maxAbs[0], d.maxAbs[1], d.maxAbs[2]});
  // The per-pixel pair budget and the verdict of `gsbump compare` (check/pair_verdict.h),
  // computed the same way, so the live line and compare never disagree on the same pixels.
  auto budget = pairBudgetFor(l.r, l.scene, Path::kGs, fb.x, fb.y);
  if (!budget.isOk()) return budget.status();
  l.livePixels = judgePair(g.value(), c.value(), budget.value());
  l.liveKey = lk;
  return Status::ok();
}

// The status line, the live difference line, the view's note and the help (or its hint).
std::vector<std::string> statusLines(DemoLoop& l, const std::string& note, double frameMs) {
  const DemoState& st = l.run.st;
  char status[256];
  char anim[64] = "";
  if (st.animated) std::snprintf(anim, sizeof anim, " | t %.3f s%s", st.time, st.playing ? " >" : "");
  std::snprintf(status, sizeof status, "%s | %s | %s | bump %s%s%s | %.1f ms", st.scene.c_str(), std::string(pathName(st.path)).c_str(),
                std::string(demoViewName(st.view)).c_str(), std::string(bumpName(st.bump)).c_str(),
                st.strength ? (" x" + sci(*st.strength)).c_str() : "", anim, frameMs);
  char ratio[32];
  std::snprintf(ratio, sizeof ratio, "%.3f", l.livePixels.maxOverBudget);
  const std::string live = "gs vs cpu max " + sci(l.liveMax) + ": " + verdictName(l.livePixels.verdict()) + ", " +
                           std::to_string(l.livePixels.over) + " px over the pair budget (max " + ratio + " of it)" +
                           (l.livePixels.unbudgeted ? ", " + std::to_string(l.livePixels.unbudgeted) + " px not checked" : "");
  l.lastStatus = status, l.lastLive = live;
  std::vector<std::string> lines = {status, live};
  if (!note.empty()) lines.push_back(note);
  if (st.help)
    for (const std::string& h : demoHelpLines()) lines.push_back(h);
  else lines.push_back("H: keys");
  return lines;
}

// After a scripted step: how many pixels of the view it changed and the overlay's lines.
void reportStep(DemoLoop& l, const ScriptStep* step, std::size_t overlayLines) {
  if (step) {
    const std::size_t changed = changedPixels(l.previous, l.viewImage);
    std::printf("script: %-14s view_changed_pixels=%zu overlay_lines=%zu->%zu %s\n", step->text.c_str(), changed, l.previousOverlayLines,
                overlayLines, describeState(l.run.st).c_str());
    std::fflush(stdout);
  }
  l.previousOverlayLines = overlayLines;
}

// One drawn frame: rebuild what changed, render the view, show it with the overlay,
// write --window-shot on the last frame. Sets `done` when the run ends with this frame.
Status drawFrame(DemoLoop& l, int frame, const ScriptStep* step, bool& done) {
  DemoRun& d = l.run;
  const auto t0 = std::chrono::steady_clock::now();
  if (Status s = updateScene(l); !s) return s;
  const glm::ivec2 fb = l.win.framebufferSize();
  if (fb.x < 1 || fb.y < 1) return Status::ok();  // minimised
  auto img = renderDemoView(l.r, l.debugViews, l.scene, d.st.view, d.st.path, d.st.diffPath, fb.x, fb.y);
  if (!img.isOk()) return img.status();
  const double frameMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  if (Status s = updateLiveDifference(l, fb); !s) return s;
  l.previous = std::move(l.viewImage);
  l.viewImage = std::move(img->image);
  l.presenter.drawImage(l.viewImage, fb.x, fb.y);
  const bool last = d.frames > 0 && frame + 1 >= d.frames;
  const bool scriptDone = !d.script.empty() && l.scriptAt >= d.script.size();
  const std::vector<std::string> lines = statusLines(l, img->note, frameMs);
  if (d.st.overlay) l.presenter.drawText(lines, fb.x, fb.y, std::max(1, std::min(fb.x, fb.y) / 256));
  if (d.windowShot && (last || (d.frames == 0 && scriptDone))) {
    // What the window shows, overlay included (the tests check that it is the
    // screenshot outside the overlay's box).
    if (Status s = writePng(*d.windowShot, l.presenter.readBackBuffer(fb.x, fb.y)); !s) return s;
  }
  l.win.setTitle("gsbump demo - " + l.lastStatus + " - " + l.lastLive);
  l.win.swapBuffers();
  if (Status s = l.r.debugLog().take("demo frame"); !s) return s;
  reportStep(l, step, d.st.overlay ? lines.size() : 0);
  printEverySecond(l, l.lastStatus + " | " + l.lastLive);
  done = last || (d.frames == 0 && scriptDone);
  return Status::ok();
}

Status runFrames(DemoLoop& l) {
  DemoRun& d = l.run;
  for (int frame = 0;; ++frame) {
    l.win.pollEvents();
    if (nothingChanged(l, frame)) continue;
    if (l.win.shouldClose() || d.st.quit) break;
    const ScriptStep* step = nullptr;
    if (frame > 0) advanceAnimation(d.st);
    if (frame > 0 && l.scriptAt < d.script.size()) {
      step = &d.script[l.scriptAt++];
      applyStep(d.st, *step);
    }
    bool done = false;
    if (Status s = drawFrame(l, frame, step, done); !s) return s;
    if (done) break;
  }
  return Status::ok();
}

}  // namespace

int runDemo(const Args& a) {
  auto run = demoRunOf(a);
  if (!run.isOk()) return fail(run.status());
  DemoRun& d = run.value();
  auto window = GlfwWindow::open({d.size.x, d.size.y, "gsbump demo", d.debug});
  if (!window.isOk()) return fail(window.status());
  GlfwWindow& win = *window.value();
  auto renderer = createRenderer(win.getProcAddress(), d.debug, "demo");
  if (!renderer.isOk()) return fail(renderer.status());
  Renderer& r = *renderer.value();
  if (d.verbose)
    std::printf("demo: %s; %s, %s, %s\n", win.describe().c_str(), r.info().vendor.c_str(), r.info().renderer.c_str(),
                r.info().version.c_str());
  DemoLoop loop(d, win, r);
  if (Status s = loop.presenter.init(); !s) return fail(s);
  DemoState& st = d.st;
  win.setHandlers({[&](int key, int mods) { demoKey(st, key, mods); },
                   [&](double dx, double dy, int button, int mods) { demoDrag(st, dx, dy, button, mods); },
                   [&](double dy) { demoScroll(st, dy); }});
  if (Status s = runFrames(loop); !s) return fail(s);
  if (d.shot && !loop.viewImage.data.empty())
    if (Status s = writePng(*d.shot, loop.viewImage); !s) return fail(s);
  if (d.verbose) std::printf("demo: %s | %s\n", describeState(st).c_str(), loop.lastLive.c_str());
  return 0;
}
#endif  // GSBUMP_NO_DEMO

}  // namespace gsb
