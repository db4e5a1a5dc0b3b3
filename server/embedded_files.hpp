// The files of server/assets, compiled into the program by
// server/embed_assets.cmake (the table is generated at build time).
#pragma once

#include <cstddef>

namespace satinflow::server {

struct EmbeddedFile {
    const char* name;            // the file's name in server/assets
    const unsigned char* bytes;  // its bytes, then a zero
    size_t size;                 // without that zero
};

extern const EmbeddedFile embedded_files[];
extern const size_t embedded_file_count;

}  // namespace satinflow::server
