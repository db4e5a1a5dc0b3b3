// `satinflow batch`: many images digitized into one folder, a few files at
// a time, each written exactly as `satinflow digitize` writes it, with a
// report of every file (DIR/batch-report.json) and files already up to date
// skipped.
#pragma once

#include <string>
#include <vector>

#include "outputs.hpp"
#include "satinflow/digitize.hpp"
#include "satinflow/sew.hpp"

namespace CLI {
class App;
}

namespace satinflow {

struct BatchOptions {
    std::vector<std::string> inputs;  // files (any extension) and folders (their images, not recursive)
    std::string out_dir;
    int jobs = 0;  // files at once; 0: all cores
    bool force = false;  // redo files that are up to date
    bool json = false;   // the report on standard output instead of the table
    DigitizeOptions digitize;
    StitchOptions stitch;
    Outputs outputs;
    // Every option that changes the outputs, as one string (options_fingerprint).
    std::string fingerprint;
};

// Name of the report in the output folder.
inline constexpr const char* batch_report_name = "batch-report.json";
// The journal of a batch that is running (or was killed): removed once the
// report is written.
inline constexpr const char* batch_journal_name = ".batch-journal.jsonl";

// The extensions a folder's files are taken with (compared without case).
bool is_batch_image_name(const std::string& file_name);

// The files of a batch in order, each folder's images sorted by name (a
// folder that is `out_dir` itself leaves out the *.preview.png, *.design.svg
// and *.inkstitch.svg of an earlier run), with the output stem of each: a stem met before gets "-2",
// "-3", ...
struct BatchInput {
    std::string path;
    std::string stem;
    std::string error;  // set when the entry is a folder that cannot be read
};
std::vector<BatchInput> batch_inputs(const std::vector<std::string>& inputs, const std::string& out_dir);

// "satinflow VERSION; name=value; ..." over the parsed options of `app` in
// the order they were added, except the positionals, the help flag and the
// options whose names (without dashes) are in `ignore`. An option not given
// counts with its default, so the same settings give the same string.
std::string options_fingerprint(const CLI::App& app, const std::vector<std::string>& ignore);

// Digitizes every input, prints the table (or the JSON report) on standard
// output, writes the report, and returns the exit code: 0 when every file is
// ok or skipped, otherwise that of the first failed file in input order (2
// bad input, 3 an output could not be written, 1 internal); 2 when there is
// no input file at all, 3 when the output folder cannot be made.
int run_batch(const BatchOptions& options);

}  // namespace satinflow
