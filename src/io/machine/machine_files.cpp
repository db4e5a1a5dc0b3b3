// Writing the chosen machine files of a plan: all encoded first, then each
// written atomically.
#include "io/machine/machine_files.hpp"

#include <filesystem>
#include <utility>

#include "io/atomic_file.hpp"
#include "satinflow/error.hpp"

namespace satinflow {

void write_machine_files(const std::string& dir, const std::string& stem, const StitchPlan& plan,
                         const std::vector<std::string>& formats) {
    std::vector<std::pair<std::string, std::string>> files;  // extension, bytes
    for (const std::string& f : formats) {
        if (f == "dst") files.emplace_back(f, dst_bytes(plan, stem));
        else if (f == "pes") files.emplace_back(f, pes_bytes(plan, stem));
        else if (f == "jef") files.emplace_back(f, jef_bytes(plan));
        else if (f == "exp") files.emplace_back(f, exp_bytes(plan));
        else if (f == "csv") files.emplace_back(f, stitch_csv(plan));
        else throw InputError("unknown machine file format '" + f + "' (known: dst, pes, jef, exp, csv)");
    }
    ensure_directory(dir);
    for (const auto& [ext, bytes] : files)
        write_file_atomic(std::filesystem::path(dir) / (stem + "." + ext), bytes);
}

}  // namespace satinflow
