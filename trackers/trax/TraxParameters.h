// The parameters of the "trax" plugin's tracker type: which program to start and how, each
// declared once here with its default, range and meaning (the default JSON and the parameter
// schema are written from this table).
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace rgbdbench::trax {

struct TraxParameters {
    // The program and its arguments, e.g. ["python3", "my_tracker.py"]; argv[0] is found on PATH.
    std::vector<std::string> command;
    // Variables added to (or replacing) rgbdbench's environment for the program.
    std::vector<std::pair<std::string, std::string>> environment;
    // Where the program runs; "" = where rgbdbench runs. Relative paths in command are
    // relative to it.
    std::string working_directory;
    // Longest wait for the reply to a frame after the first, seconds; 0 = no limit.
    double timeout_s = 30.0;
    // Longest wait for the hello and for the reply to the first frame (the program starting
    // up, loading its model, initialising), seconds; 0 = no limit.
    double startup_timeout_s = 120.0;
    // How images are sent: "auto" = each frame's own files where the tracker takes paths and the
    // file holds what TraX means (8-bit colour; depth in plain millimetres), else raw pixels
    // ("memory") or, failing that, PNG ("buffer"); "path", "memory" or "buffer" insist.
    std::string image_format = "auto";
};

// Reads a JSON object; missing keys keep their defaults. Throws rgbdbench::BadParameters naming
// the key for an unknown key, a wrong type or a bad value (an empty command included).
TraxParameters ParseTraxParameters(const std::string& json);

const char* TraxDefaultParametersJson();
const char* TraxParameterSchemaJson();

}  // namespace rgbdbench::trax
