// A shared library opened at run time and its functions looked up by name.
// Source: POSIX dlopen(3), dlsym(3), dlerror(3).
#include "sim/render/shared_library.h"

#include <dlfcn.h>

#include <stdexcept>

namespace dsloc {

SharedLibrary::SharedLibrary(const std::string& soname, const std::string& package)
    : soname_(soname) {
  handle_ = ::dlopen(soname.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle_ == nullptr) {
    const char* why = ::dlerror();
    throw LibraryLoadError("cannot load " + soname + " (" + (why ? why : "unknown reason") +
                           "); install " + package);
  }
}

// Not dlclose'd: libraries such as OSMesa's LLVM keep threads and atexit handlers that must not
// outlive their code, so the process keeps the library until it exits.
SharedLibrary::~SharedLibrary() = default;

void* SharedLibrary::Symbol(const char* name) const {
  ::dlerror();
  void* f = ::dlsym(handle_, name);
  if (f == nullptr) {
    throw LibraryLoadError(soname_ + " has no function " + name + " (an unexpected version?)");
  }
  return f;
}

}  // namespace dsloc
