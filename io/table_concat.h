// Joining CSV tables that the toolkit wrote in parts (features or tracks of N shards, or of
// several runs) into the one table a single job writes (`sdhcal merge`, issue 17).
#pragma once

#include <string>
#include <vector>

namespace sdhcal {

/// Writes `output` (atomically): the leading lines of the first part up to and including its
/// header (the first line that is not a "#" comment), then the data lines of every part in
/// order, each ended by "\n". Every part's leading lines must equal the first part's byte for
/// byte. Throws InputError naming the part and line that differ, OutputError on a failed
/// write. Parts are streamed: memory holds one line.
void ConcatenateCsvTables(const std::vector<std::string>& parts, const std::string& output);

}  // namespace sdhcal
