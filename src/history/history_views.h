#pragma once
// The history of cells as text for the terminal (`bench history`) and as a self-contained HTML
// page (history.html: the report's look, inline SVG, nothing fetched): each cell's figure over
// its sessions with its repeats' range, the steps marked, and at each step what changed.
#include <string>
#include <vector>

#include "src/history/history_model.h"

namespace bench {

std::string historyText(const std::vector<CellHistory>& cells);
std::string historyHtml(const std::vector<CellHistory>& cells, const std::string& title, const std::string& database);

}  // namespace bench
