// lgt train --ranks N: a data-parallel training on this machine, N ranks as N processes.
#pragma once

#include <string>

namespace lgt::cli {

// Starts `ranks` copies of this lgt with this process's command line minus --ranks, plus
// --world-size N --rank r --master 127.0.0.1:<a free port>. Rank 0 writes to our stdout
// and stderr, rank r > 0 to <checkpoint>.rank<r>.log. SIGINT/SIGTERM are passed on once to
// every rank (they stop together after an agreed step and rank 0 saves); waits for all.
// Returns the first non-zero exit code of the ranks (0 when all succeeded).
int launch_local_ranks(int ranks, const std::string& checkpoint);

}  // namespace lgt::cli
