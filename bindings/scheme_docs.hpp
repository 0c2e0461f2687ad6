#pragma once
// The scheme lists of the docstrings (simulate, Servo, ...), written from the scheme registry
// (servo/scheme.hpp) so that no docstring keeps a hand list of names.

#include <string>

#include "visualservo/servo/scheme.hpp"

namespace visualservo::bindings {

/// A blank line, then one numpydoc-indented line per scheme ("    'ibvs': image points, eq. (2)."),
/// the schemes simulate() runs only when `simulated_only`.
inline std::string scheme_entries(bool simulated_only) {
  std::string out = "\n";  // reStructuredText: a blank line before the list
  for (const SchemeTraits& t : EnumNames<Scheme>::table) {
    if (simulated_only && !t.simulated) continue;
    std::string line = std::string("    - '") + t.name + "': " + t.summary;
    if (t.stereo && !t.monocular) line += " (stereo rig)";
    if (t.interaction) line += " (takes `interaction`)";
    line += ".";
    // Wrap at 96 columns under the entry's text.
    while (line.size() > 96) {
      std::size_t cut = line.rfind(' ', 96);
      if (cut == std::string::npos || cut <= 8) break;
      out += line.substr(0, cut) + "\n";
      line = "      " + line.substr(cut + 1);
    }
    out += line + "\n";
  }
  return out;
}

}  // namespace visualservo::bindings
