#include "util/shared_library.hpp"

#include <dlfcn.h>

namespace satinflow {

void* open_shared_library(const char* soname, const char* purpose, std::string& error) {
    // RTLD_LOCAL: its symbols serve only our lookups (which also search the
    // libraries it depends on). A library already loaded (librsvg brings
    // Cairo, HarfBuzz brings FreeType) is the same one, not a second copy.
    void* library = ::dlopen(soname, RTLD_NOW | RTLD_LOCAL);
    if (!library) {
        const char* why = ::dlerror();
        error = std::string(purpose) + " " + soname + ": " + (why ? why : "not found");
    }
    return library;
}

void* shared_library_symbol(void* library, const char* soname, const char* name, std::string& error) {
    ::dlerror();
    void* symbol = ::dlsym(library, name);
    if (!symbol) error = std::string(soname) + " has no " + name;
    return symbol;
}

}  // namespace satinflow
