// gsbump platform: one on-screen window with an OpenGL 4.5 core context (GLFW).
//
// The only file pair that includes GLFW. Like the headless backends it hands the
// renderer a GetProcAddress function and nothing else; input arrives as plain events
// (GLFW's key codes, which are ASCII for letters, digits and punctuation) so that the
// demo's handlers can be driven by a script through exactly the same functions.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include <glm/glm.hpp>

#include <gsbump/core/status.h>
#include "platform/context.h"

namespace gsb {

// Key codes of the keys the demo uses that are not printable ASCII (GLFW's values).
enum WindowKey : int {
  kKeyEscape = 256,
  kKeyEnter = 257,
  kKeyTab = 258,
  kKeyRight = 262,
  kKeyLeft = 263,
  kKeyDown = 264,
  kKeyUp = 265,
  kKeyPageUp = 266,
  kKeyPageDown = 267,
  kKeyKeypadSubtract = 333,
  kKeyKeypadAdd = 334,
};
enum WindowMod : int { kModShift = 1, kModControl = 2, kModAlt = 4 };
enum WindowButton : int { kButtonLeft = 0, kButtonRight = 1, kButtonMiddle = 2 };

struct WindowHandlers {
  std::function<void(int key, int mods)> key;                            // press and repeat
  std::function<void(double dx, double dy, int button, int mods)> drag;  // pixels, a button held
  std::function<void(double dy)> scroll;                                 // wheel notches, + = away
};

struct WindowOptions {
  int width = 512, height = 512;
  std::string title = "gsbump";
  bool debug = false;  // debug context (KHR_debug output)
};

class GlfwWindow {
 public:
  // Fails with kContextFailed, one line: "no display ..." when there is no display to
  // open (DISPLAY and WAYLAND_DISPLAY unset, or the server refused), otherwise GLFW's
  // own message for the step that failed.
  static Result<std::unique_ptr<GlfwWindow>> open(const WindowOptions& options);
  ~GlfwWindow();
  GlfwWindow(const GlfwWindow&) = delete;
  GlfwWindow& operator=(const GlfwWindow&) = delete;

  GetProcAddressFn getProcAddress() const;
  std::string describe() const;  // "GLFW 3.3.8 X11 GLX ..., window 512x512"
  void setHandlers(WindowHandlers handlers);
  void setTitle(const std::string& title);
  bool shouldClose() const;
  void requestClose();
  void pollEvents();
  void waitEvents(double timeoutSeconds);  // until an event arrives or the timeout passes
  void swapBuffers();
  glm::ivec2 framebufferSize() const;
  bool takeDamage();  // true once after the window system asked for a redraw (expose)

 private:
  GlfwWindow() = default;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gsb
