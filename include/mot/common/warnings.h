#pragma once
// Warnings: things MoT accepted but a user should know (an SRDF entry skipped, a URDF inertia bounded).
// Each text is printed once per process on stderr as "MoT warning: <text>", one line; a repeated text is
// not printed again. Whoever raised it also keeps it (e.g. ModelInterface::loadWarnings()), so a
// program or a test reads them without parsing stderr.
#include <string>

namespace mot {

/// Reports `text`: printed on stderr the first time this process sees it.
void warn(const std::string& text);

}  // namespace mot
