#pragma once
// Warnings: things MoT accepted but a user should know (an SRDF entry skipped, a URDF inertia bounded).
// Each text is printed once per process on stderr as "MoT warning: <text>", one line; a repeated text is
// counted but not printed again. Whoever raised it also keeps it (e.g. ModelInterface::loadWarnings()), so a
// program or a test reads them without parsing stderr.
#include <cstddef>
#include <functional>
#include <string>

namespace mot {

/// Reports `text` (printed on stderr the first time this process sees it, or handed to the sink).
void warn(const std::string& text);

/// Number of warnings raised by this process (repeats included).
std::size_t warningCount();

/// Replaces stderr by `sink` (nullptr: back to stderr); returns the previous sink (an application's log).
/// The sink is called once per distinct text, like stderr.
std::function<void(const std::string&)> setWarningSink(std::function<void(const std::string&)> sink);

}  // namespace mot
