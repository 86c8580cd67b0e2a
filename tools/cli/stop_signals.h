// Ctrl-C (SIGINT) and SIGTERM as a request to stop between steps, so reports end with whole rows.
#pragma once

namespace rlbridge::cli {

// The first SIGINT or SIGTERM is recorded and nothing else happens; a second one gets the default
// action (the process ends at once), for a run stuck inside a step.
void InstallStopSignalHandlers();

// The signal number received, or 0.
int ReceivedStopSignal();

}  // namespace rlbridge::cli
