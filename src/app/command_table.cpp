// The command table: every command's usage and options, in one place. parseArgs reads a
// command's options from its row; `gsbump help CMD` prints the same row.
#include <algorithm>
#include <cstdio>
#include <deque>
#include <string>

#include <gsbump/core/path.h>
#include "app/bake_cmd.h"
#include "app/commands.h"
#include "app/demo.h"
#include "app/session.h"
#include "app/study.h"
#include "app/tangents_cmd.h"
#include "app/text.h"
#include "bake/bake_frames.h"

namespace gsb {
namespace {

// A string the table's const char* fields may point at for the program's lifetime.
const char* keep(std::string s) {
  static std::deque<std::string> kept;
  return kept.emplace_back(std::move(s)).c_str();
}

// The methods with a naive formulation, from the method registry (core/path.h).
std::string naiveMethods() {
  std::string s;
  for (const Method& m : kMethods)
    if (m.naive) s += (s.empty() ? "" : ", ") + std::string(m.name);
  return s;
}

// Options several commands share, with the same meaning in each.
const OptionSpec kBackend{"backend", "egl|osmesa", "headless GL 4.5 core backend (default egl; never switched)"};
const OptionSpec kBackendBoth{"backend", "egl|osmesa", "only this backend (default: egl, then osmesa)"};
const OptionSpec kSize{"size", "WxH", "image size (default 512x512, at most 8192x8192)"};
const OptionSpec kTess{"tess", "S,T", "tessellation of parametric scenes (torus, grids)"};
const OptionSpec kNormalMap{"normal-map", "FILE.png", "replace every material's normal map"};
const OptionSpec kHeightMap{"height-map", "FILE.png", "replace every material's height map (red channel)"};
const OptionSpec kBumpStrength{"bump-strength", "X", "height-map relief in texels (>= 0)"};
const OptionSpec kMesh{"mesh", "FILE", "a Wavefront OBJ or glTF 2.0 (.gltf, .glb) file as the scene, instead of --scene"};
const OptionSpec kMeshCase{"mesh", "FILE", "a Wavefront OBJ or glTF 2.0 file's mesh as one more case"};
const OptionSpec kStrict{"strict", nullptr, "what the loader would skip or replace with a warning is an error (exit 2)"};
const OptionSpec kDisplace{"displace", "AMOUNT",
                           "displacement mapping (brick-wall, two-planes, torus): vertices move along the normal by "
                           "AMOUNT * height"};
const OptionSpec kDetailBump{"detail-bump", nullptr, "with --displace: keep the normal map on the displaced surface"};
const OptionSpec kShadows{"shadows", nullptr, "a shadow map for light 0, used by every path"};
const OptionSpec kOrbit{"orbit", "YAW,PITCH,DIST", "camera around the scene's target, degrees and units"};
const OptionSpec kLight{"light", "X,Y,Z", "world position of the first light"};
const OptionSpec kFormulation{"formulation", "robust|naive",
                              keep("frame setup of " + naiveMethods() + " (default robust; naive = as published)")};
const OptionSpec kGlDebug{"gl-debug", nullptr, "KHR_debug output; high-severity messages fail the run"};
const OptionSpec kVerbose{"verbose", nullptr, "log the context and GL_VENDOR / RENDERER / VERSION"};
const OptionSpec kVerboseTables{"verbose", nullptr,
                                "the full tables (every pair and check) and the GL context and GL_VENDOR / RENDERER / "
                                "VERSION"};
const OptionSpec kJson{"json", nullptr, "the results as JSON on stdout instead of the text report"};
const OptionSpec kFault{"fault", "NAME",
                        "build the gs path with a known bug (flip-bitangent, no-gram-schmidt, swap-texcoords, "
                        "no-normalize, displace-no-half-texel, normal-unskinned, morph-weight-ignored) to see the checks catch it"};
const OptionSpec kScene{"scene", "S", "a scene of `gsbump scenes`"};
const OptionSpec kTime{"time", "SECONDS", "a --mesh file's pose: its animation at this time (clamped to its keys)"};
const OptionSpec kAnimation{"animation", "NAME|INDEX", "which of the file's animations --time plays (default 0)"};

std::vector<OptionSpec> compareOptions(const char* scene) {
  return {{"scene", "S|all", scene},
          kMesh,
          {"out-dir", "DIR", "images, difference and heat maps (default gsbump-out)"},
          kSize,
          kTess,
          kNormalMap,
          kHeightMap,
          kBumpStrength,
          kDisplace,
          kDetailBump,
          kShadows,
          kStrict,
          kTime,
          kAnimation,
          kFormulation,
          kFault,
          kJson,
          kVerboseTables,
          kGlDebug};
}

std::vector<CommandSpec> buildTable() {
  std::vector<CommandSpec> t;
  t.push_back({"", "[--backend B] [--scene S] [--verbose] [--json]",
               "the main job: compare every scene through every path on egl and osmesa; the first line is PASS or\n"
               "FAIL (exit 1 if an equivalence check fails), then one line per scene and backend",
               compareOptions("only this scene (default all)"), cmdMain});
  t.back().options.insert(t.back().options.begin(), kBackendBoth);
  t.push_back({"scenes", "", "list the scenes", {kBackend}, cmdScenes});
  t.push_back({"render",
               "--scene S|--mesh FILE --path P --out FILE.png [--size WxH]",
               "render one scene through one path to a PNG (--out - writes it to stdout)",
               {kScene,
                kMesh,
                {"path", "P", keep(methodList(kInRender) + " (analytic: torus only)")},
                {"out", "FILE.png", "the image; an existing FIFO or device is written through, a symlink followed"},
                kSize,
                kBackend,
                kTess,
                kNormalMap,
                kHeightMap,
                kBumpStrength,
                kDisplace,
                kDetailBump,
                kShadows,
                kStrict,
                kTime,
                kAnimation,
                kOrbit,
                kLight,
                kFormulation,
                kGlDebug,
                kVerbose},
               cmdRender});
  t.push_back({"compare", "--scene S|all|--mesh FILE|DIR [FILE|DIR ...] [--out-dir DIR] [--size WxH] [--json]",
               "compare one scene (or all) through every path on one backend; report as for the main job.\n"
               "Several mesh files, or folders (every .obj, .gltf and .glb under them): one batch, the verdict\n"
               "over all of them first, then a line per file (pass, FAIL with its worst check, or refused with\n"
               "the loader's named error) and the refusals by name; exit 0 when every loaded file passes\n"
               "(--strict: a refused file is exit 2)",
               compareOptions("the scene, or all"), cmdCompare, "FILE|DIR", true});
  t.back().options.insert(t.back().options.begin() + 1, kBackend);
  for (OptionSpec& o : t.back().options)
    if (std::string(o.name) == "mesh")
      o = {"mesh", "FILE|DIR", "a Wavefront OBJ or glTF 2.0 file as the scene; a folder, or more files and folders after it: a batch"};
  t.push_back({"stability",
               "[--json] [--mesh FILE]",
               "the numerical-stability battery, robust vs naive, on egl and osmesa",
               {kBackendBoth, kMeshCase, kStrict, kJson, kVerbose, kGlDebug},
               cmdStability});
  t.push_back({"bench",
               "[--quick] [--headline|--motion] [--runs N] [--ci-budget S] [--out-dir DIR] [--quiet] [--mesh FILE]",
               "error against run time: CSV, table and log-log plots; ratios of frame times with 95% intervals",
               {{"quick", nullptr, "the small sweep CI runs"},
                {"headline", nullptr, "only the geometry-bound and fragment-bound headline cases (no displacement, no motion)"},
                {"motion", nullptr, "only the moving mesh: a skinned tube bent anew each round, and the carried tangents' error"},
                {"runs", "N", "rounds per case before any are added, 1..1000 (default 7)"},
                {"ci-budget", "S",
                 "seconds of added rounds per case while an interval is wider than ±10%, 0..3600 "
                 "(default 60; 3 with --quick)"},
                {"out-dir", "DIR", "bench.csv, ratios.csv and the plots (default gsbump-out/bench)"},
                {"quiet", nullptr, "no progress line on stderr"},
                kMeshCase,
                kStrict,
                kBackend,
                kVerbose,
                kGlDebug},
               cmdBench});
  t.push_back({"demo",
               "[--scene S] [--path P] [--view V] [--size WxH] [--frames N --screenshot FILE.png]",
               "a window (GLFW, GL 4.5 core): orbit, light, scene/path/bump/view switching, live gs-vs-cpu\n"
               "difference; H shows the keys; exit 3 without a display",
               {{"scene", "S", "the first scene (default torus)"},
                kMesh,
                {"path", "P", "the first path (default gs)"},
                {"view", "V", "shaded, normal-map, frames, handedness, difference, fallback"},
                {"size", "WxH", "window size (default 512x512, at most 4096x4096)"},
                {"frames", "N", "draw N frames and exit (1..1000000)"},
                {"screenshot", "FILE.png", "after --frames: the last frame's image"},
                {"window-shot", "FILE.png", "after --frames: the window's back buffer"},
                {"script", "KEYS", "keys to press, one per frame (see H in the window)"},
                kTess,
                kNormalMap,
                kHeightMap,
                kBumpStrength,
                kOrbit,
                kLight,
                kTime,
                kAnimation,
                kGlDebug,
                kVerbose},
               runDemo});
  t.push_back({"study",
               "--scene S|--mesh FILE --out DIR [--size WxH]",
               "what docs/study shows, for any scene: per-triangle frames (CSV), height, normal, frame,\n"
               "handedness and difference images, index.html",
               {kScene,
                kMesh,
                {"out", "DIR", "the folder it writes"},
                {"size", "WxH", "image size (default 256x256, at most 4096x4096)"},
                kBackend,
                kTess,
                kStrict,
                kTime,
                kAnimation,
                kGlDebug,
                kVerbose},
               runStudy});
  t.push_back({"tangents",
               "MESH --method M --out FILE.glb|FILE.gltf [--csv FILE.csv] [--strict]",
               "export tangents with handedness: a glTF or GLB with TANGENT, the CSV when asked (docs/formats.md)",
               {{"method", "M", keep(methodList(kInTangents))},
                {"out", "FILE", "the copy: FILE.glb a GLB, FILE.gltf (or FILE without extension) a .gltf"},
                {"csv", "FILE", "also write one CSV row per corner or vertex (tangent, w, flags) to FILE"},
                kStrict,
                kTime,
                kAnimation,
                kBackend,
                kGlDebug,
                kVerbose},
               runTangents,
               "MESH"});
  t.push_back({"bake",
               "--high HIGH --low LOW --method M --out MAP.png [--size WxH] [--max-distance D] [--16bit] [--check]",
               "bake HIGH's normals into LOW's texture layout as the tangent-space map method M's frame expects\n"
               "(Embree rays along LOW's normals, docs/bake.md); --check reads the map back and draws LOW with it\n"
               "through every method, verdict first (exit 1 unless the map round-trips and M draws it best)",
               {{"high", "FILE", "the detailed mesh (OBJ or glTF): its normals are baked"},
                {"low", "FILE", "the mesh the map is for (OBJ or glTF): its first texture coordinates are the layout"},
                {"method", "M", keep(std::string("the runtime frame the map is for: ").append(bakeableMethodList()))},
                {"out", "MAP.png", "the map, RGB, written only when complete"},
                {"size", "WxH", "the map's size (default 1024x1024, at most 8192x8192)"},
                {"max-distance", "D", "how far rays reach each way from LOW (default 5% of both meshes' bounding-box diagonal)"},
                {"dilate", "N", "passes of dilation past the UV islands' edges, 0..1024 (default 16)"},
                {"16bit", nullptr, "16 bits per channel (the renderer and --check's images sample it as 8)"},
                {"check", nullptr, "the round trip: texture space from the written file, then images through every method"},
                {"check-size", "WxH", "with --check: each view's image (default 256x256)"},
                {"threads", "N", "ray-casting threads (default: every core)"},
                {"fault", "NAME", "bake with a known bug (flip-handedness, renormalized) to see --check catch it"},
                {"quiet", nullptr, "no progress on stderr"},
                kStrict,
                kBackend,
                kGlDebug,
                kVerbose},
               runBake});
  t.push_back({"help", "[CMD]", "this overview, or one command's usage and options", {}, nullptr, "CMD"});
  return t;
}

const std::vector<CommandSpec>& table() {
  static const std::vector<CommandSpec> t = buildTable();
  return t;
}

const CommandSpec* findCommand(const std::string& name) {
  for (const CommandSpec& c : table())
    if (name == c.name) return &c;
  return nullptr;
}

std::set<std::string> everyOption() {
  std::set<std::string> all;
  for (const CommandSpec& c : table())
    for (const OptionSpec& o : c.options) all.insert(o.name);
  return all;
}

std::string commandList() {
  std::string s;
  for (const CommandSpec& c : table())
    if (*c.name) s += (s.empty() ? "" : ", ") + std::string(c.name);
  return s;
}

// "  --name ARG    help", the help wrapped under its own column.
void printOption(const OptionSpec& o) {
  std::string head = "  --" + std::string(o.name) + (o.arg ? " " + std::string(o.arg) : "");
  head += std::string(head.size() < 30 ? 30 - head.size() : 1, ' ');
  for (const std::string& line : wrap(o.help, head, std::string(30, ' '))) std::printf("%s\n", line.c_str());
}

void printCommandHelp(const CommandSpec& c) {
  std::printf("usage: gsbump%s%s %s\n\n%s\n", *c.name ? " " : "", c.name, c.synopsis, c.summary);
  if (!c.options.empty()) std::printf("\noptions:\n");
  for (const OptionSpec& o : c.options) printOption(o);
  std::printf("  -h, --help                  this usage\n");
}

void printOverview() {
  std::printf(
      "gsbump: tangent-space bump mapping with the frame built in a geometry shader,\n"
      "checked against a CPU Lengyel path.\n\ncommands:\n");
  for (const CommandSpec& c : table()) {
    const std::string head = "  gsbump" + std::string(*c.name ? " " : "") + c.name;
    if (*c.synopsis) std::printf("%-18s %s\n", head.c_str(), c.synopsis);
    else std::printf("%-18s ", head.c_str());
    std::string summary = c.summary;
    for (std::size_t at = 0; (at = summary.find('\n', at)) != std::string::npos; at += 20)
      summary.replace(at, 1, "\n" + std::string(19, ' '));
    std::printf("%*s%s\n", *c.synopsis ? 19 : 0, "", summary.c_str());
  }
  std::printf(
      "\n`gsbump help CMD` or `gsbump CMD --help` lists a command's options.\n"
      "paths (the method registry, core/path.h):\n%s"
      "exit codes: 0 ok, 1 failed check or GL failure, 2 usage or input error, 3 no GL context\n",
      methodHelp(kInRender).c_str());
}

int runHelp(const Args& a) {
  if (!a.positional) {
    printOverview();
    return 0;
  }
  const CommandSpec* c = findCommand(*a.positional);
  if (!c || !*c->name)
    return fail(makeError(ErrorCode::kUsage, "help: unknown command '" + *a.positional + "' (commands: " + commandList() + ")"));
  printCommandHelp(*c);
  return 0;
}

}  // namespace

int runCli(int argc, char** argv) {
  const bool named = argc >= 2 && argv[1][0] != '-';
  const std::string name = named ? argv[1] : "";
  const CommandSpec* c = findCommand(name);
  if (!c) return fail(makeError(ErrorCode::kUsage, "unknown command '" + name + "' (commands: " + commandList() + ")"));
  auto parsed = parseArgs(argc, argv, named ? 2 : 1, *c, everyOption());
  if (!parsed.isOk()) return fail(parsed.status());
  const Args& a = parsed.value();
  if (!*c->name && a.help) {  // `gsbump --help`: the overview, the main job's options with it
    printOverview();
    std::printf("\nthe main job's options (`gsbump help` lists the commands):\n");
    for (const OptionSpec& o : c->options) printOption(o);
    return 0;
  }
  if (a.help) {
    printCommandHelp(*c);
    return 0;
  }
  return c->run ? c->run(a) : runHelp(a);
}

}  // namespace gsb
