#include "mot/common/blocks.h"

#include <stdexcept>

namespace mot {

void checkBlocks(const Blocks& blocks, int n, const std::string& owner) {
  int total = 0;
  for (const Block& b : blocks) {
    if (b.size <= 0 || b.name.empty())
      throw std::invalid_argument(owner + ": block '" + b.name + "' needs a name and a positive size");
    total += b.size;
  }
  if (total != n)
    throw std::invalid_argument(owner + ": its blocks have " + std::to_string(total) + " variables, it has " +
                                std::to_string(n));
}

}  // namespace mot
