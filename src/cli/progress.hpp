// A progress bar on stderr for long runs (singularities --search, map, sweep), only where stderr
// is a terminal: scripts and pipes get no control characters.
#pragma once

#include <functional>

namespace moro::cli {

// "\rLABEL [#####     ]  40%" on stderr; at fraction >= 1 the line is cleared. Not thread-safe:
// call it from one thread.
void progress_bar(const char* label, double fraction);

// progress_bar with `label` where stderr is a terminal, else an empty function.
std::function<void(double)> terminal_progress(const char* label);

}  // namespace moro::cli
