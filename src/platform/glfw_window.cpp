#include "platform/glfw_window.h"

#include <cstdlib>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace gsb {
namespace {

std::string g_lastError;  // GLFW reports errors through a callback, not return values
void onError(int code, const char* text) { g_lastError = std::string(text ? text : "") + " (GLFW error " + std::to_string(code) + ")"; }

bool envSet(const char* name) {
  const char* v = std::getenv(name);
  return v && *v;
}

}  // namespace

struct GlfwWindow::Impl {
  GLFWwindow* window = nullptr;
  WindowHandlers handlers;
  double lastX = 0, lastY = 0;
  bool havePos = false;
  int width = 0, height = 0;
  bool damaged = false;  // the window system asked for a redraw
};

Result<std::unique_ptr<GlfwWindow>> GlfwWindow::open(const WindowOptions& o) {
  if (!envSet("DISPLAY") && !envSet("WAYLAND_DISPLAY"))
    return makeError(ErrorCode::kContextFailed,
                     "demo: no display (DISPLAY is not set); use 'gsbump render' for headless images, or run the demo under xvfb-run");
  glfwSetErrorCallback(onError);
  g_lastError.clear();
  if (!glfwInit())
    return makeError(ErrorCode::kContextFailed,
                     "demo: no display could be opened (" + g_lastError + "); use 'gsbump render' for headless images");
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_OPENGL_DEBUG_CONTEXT, o.debug ? GLFW_TRUE : GLFW_FALSE);
  glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
  glfwWindowHint(GLFW_RED_BITS, 8);
  glfwWindowHint(GLFW_GREEN_BITS, 8);
  glfwWindowHint(GLFW_BLUE_BITS, 8);
  glfwWindowHint(GLFW_SRGB_CAPABLE, GLFW_FALSE);
  GLFWwindow* w = glfwCreateWindow(o.width, o.height, o.title.c_str(), nullptr, nullptr);
  if (!w) {
    const std::string why = g_lastError;
    glfwTerminate();
    return makeError(ErrorCode::kContextFailed, "demo: could not open a " + std::to_string(o.width) + "x" + std::to_string(o.height) +
                                                    " window with a GL 4.5 core context: " + why);
  }
  std::unique_ptr<GlfwWindow> win(new GlfwWindow());
  win->impl_ = std::make_unique<Impl>();
  win->impl_->window = w;
  win->impl_->width = o.width, win->impl_->height = o.height;
  glfwSetWindowUserPointer(w, win->impl_.get());
  glfwMakeContextCurrent(w);
  glfwSwapInterval(0);
  glfwSetKeyCallback(w, [](GLFWwindow* wnd, int key, int, int action, int mods) {
    auto* i = static_cast<Impl*>(glfwGetWindowUserPointer(wnd));
    if ((action == GLFW_PRESS || action == GLFW_REPEAT) && i->handlers.key) i->handlers.key(key, mods);
  });
  glfwSetCursorPosCallback(w, [](GLFWwindow* wnd, double x, double y) {
    auto* i = static_cast<Impl*>(glfwGetWindowUserPointer(wnd));
    const double dx = x - i->lastX, dy = y - i->lastY;
    const bool had = i->havePos;
    i->lastX = x, i->lastY = y, i->havePos = true;
    if (!had || !i->handlers.drag) return;
    int mods = 0;
    if (glfwGetKey(wnd, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS || glfwGetKey(wnd, GLFW_KEY_RIGHT_SHIFT) == GLFW_PRESS) mods |= kModShift;
    if (glfwGetKey(wnd, GLFW_KEY_LEFT_CONTROL) == GLFW_PRESS || glfwGetKey(wnd, GLFW_KEY_RIGHT_CONTROL) == GLFW_PRESS) mods |= kModControl;
    if (glfwGetKey(wnd, GLFW_KEY_LEFT_ALT) == GLFW_PRESS || glfwGetKey(wnd, GLFW_KEY_RIGHT_ALT) == GLFW_PRESS) mods |= kModAlt;
    for (int b : {kButtonLeft, kButtonRight, kButtonMiddle})
      if (glfwGetMouseButton(wnd, b) == GLFW_PRESS) {
        i->handlers.drag(dx, dy, b, mods);
        break;
      }
  });
  glfwSetWindowRefreshCallback(w, [](GLFWwindow* wnd) { static_cast<Impl*>(glfwGetWindowUserPointer(wnd))->damaged = true; });
  glfwSetScrollCallback(w, [](GLFWwindow* wnd, double, double dy) {
    auto* i = static_cast<Impl*>(glfwGetWindowUserPointer(wnd));
    if (i->handlers.scroll) i->handlers.scroll(dy);
  });
  return win;
}

GlfwWindow::~GlfwWindow() {
  if (impl_ && impl_->window) {
    glfwDestroyWindow(impl_->window);
    glfwTerminate();
  }
}

GetProcAddressFn GlfwWindow::getProcAddress() const {
  return [](const char* name) -> GlProc { return reinterpret_cast<GlProc>(glfwGetProcAddress(name)); };
}

std::string GlfwWindow::describe() const {
  const glm::ivec2 fb = framebufferSize();
  return std::string("GLFW ") + glfwGetVersionString() + ", window " + std::to_string(impl_->width) + "x" + std::to_string(impl_->height) +
         " (framebuffer " + std::to_string(fb.x) + "x" + std::to_string(fb.y) + ")";
}

void GlfwWindow::setHandlers(WindowHandlers handlers) { impl_->handlers = std::move(handlers); }
void GlfwWindow::setTitle(const std::string& title) { glfwSetWindowTitle(impl_->window, title.c_str()); }
bool GlfwWindow::shouldClose() const { return glfwWindowShouldClose(impl_->window); }
void GlfwWindow::requestClose() { glfwSetWindowShouldClose(impl_->window, GLFW_TRUE); }
void GlfwWindow::pollEvents() { glfwPollEvents(); }
void GlfwWindow::waitEvents(double timeoutSeconds) { glfwWaitEventsTimeout(timeoutSeconds); }
void GlfwWindow::swapBuffers() { glfwSwapBuffers(impl_->window); }

bool GlfwWindow::takeDamage() {
  const bool d = impl_->damaged;
  impl_->damaged = false;
  return d;
}

glm::ivec2 GlfwWindow::framebufferSize() const {
  int w = 0, h = 0;
  glfwGetFramebufferSize(impl_->window, &w, &h);
  return {w, h};
}

}  // namespace gsb
