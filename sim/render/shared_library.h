// A shared library opened at run time (dlopen) and its functions looked up by name, so that dsloc
// loads OSMesa and FFmpeg only when it renders or encodes. Source: POSIX dlopen(3), dlsym(3).
#pragma once

#include <stdexcept>
#include <string>

namespace dsloc {

// A library that cannot be opened, or lacks a function: what to install is in the message.
class LibraryLoadError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class SharedLibrary {
 public:
  // Opens `soname` (e.g. "libOSMesa.so.8"); throws LibraryLoadError naming it, the loader's
  // reason and `package` (what to install) when it cannot.
  SharedLibrary(const std::string& soname, const std::string& package);
  ~SharedLibrary();  // the library stays loaded while any of its functions may be in use
  SharedLibrary(const SharedLibrary&) = delete;
  SharedLibrary& operator=(const SharedLibrary&) = delete;

  // The address of `name` in the library or the libraries it depends on; throws
  // LibraryLoadError when absent.
  void* Symbol(const char* name) const;
  // Symbol(name) as the function pointer type F.
  template <typename F>
  F Function(const char* name) const {
    return reinterpret_cast<F>(Symbol(name));
  }

 private:
  void* handle_ = nullptr;
  std::string soname_;
};

}  // namespace dsloc
