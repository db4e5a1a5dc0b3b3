// Libraries loaded when first needed instead of with the program: Cairo
// (the preview, SVG rendering), FreeType, HarfBuzz and Fontconfig (text) and
// librsvg (SVG input) bring some twenty more shared libraries (X11's, GLib,
// ...) that a run of the skeleton command never calls, and loading them at
// every start cost about half of the start (some 3 of 7 ms here).
//
// A library's functions are a struct of pointers, one a function, named as
// the function and typed by its declaration in the library's own header, so
// that a call reads as before with the struct in front: cairo().cairo_paint(cr).
// The struct is made from a list of the names (an X macro):
//
//   #define MY_FUNCTIONS(X) X(cairo_create) X(cairo_paint)
//   struct MyLibrary { MY_FUNCTIONS(SATINFLOW_LIBRARY_FUNCTION) };
//   ... load_library<MyLibrary>("libcairo.so.2", "the preview needs", [](auto& find, MyLibrary& l) {
//           MY_FUNCTIONS(SATINFLOW_FIND_FUNCTION) });
#pragma once

#include <stdexcept>
#include <string>
#include <type_traits>

namespace satinflow {

#define SATINFLOW_LIBRARY_FUNCTION(name) decltype(&::name) name = nullptr;
#define SATINFLOW_FIND_FUNCTION(name) find(l.name, #name);

// dlopen(soname, RTLD_NOW | RTLD_LOCAL), never closed; nullptr with the
// reason in `error` ("<purpose> <soname>: <dlerror>") when it fails.
void* open_shared_library(const char* soname, const char* purpose, std::string& error);
// dlsym; nullptr with the reason in `error` when the symbol is missing.
void* shared_library_symbol(void* library, const char* soname, const char* name, std::string& error);

// The functions of a library, or the reason they cannot be had. `fill`
// receives a finder, find(pointer, name), and the struct to fill.
template <class Functions>
struct LoadedLibrary {
    Functions functions{};
    std::string error;  // empty when every function was found
};

template <class Functions, class Fill>
LoadedLibrary<Functions> load_library(const char* soname, const char* purpose, Fill&& fill) {
    LoadedLibrary<Functions> out;
    void* library = open_shared_library(soname, purpose, out.error);
    if (!library) return out;
    auto find = [&](auto& function, const char* name) {
        if (!out.error.empty()) return;
        function = reinterpret_cast<std::remove_reference_t<decltype(function)>>(
            shared_library_symbol(library, soname, name, out.error));
    };
    fill(find, out.functions);
    return out;
}

// The functions, or std::runtime_error with the reason they cannot be had.
template <class Functions>
const Functions& functions_or_throw(const LoadedLibrary<Functions>& loaded) {
    if (!loaded.error.empty()) throw std::runtime_error(loaded.error);
    return loaded.functions;
}

}  // namespace satinflow
