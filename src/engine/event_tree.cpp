#include "engine/event_tree.h"

namespace knudsen::engine {

EventTree::EventTree(int slots) : slots_(slots), leaves_(4) {
  while (leaves_ < static_cast<std::size_t>(slots)) leaves_ *= 4;
  key_.assign(2 * leaves_, kNever);
  slot_.assign(2 * leaves_, 0);
  for (std::size_t k = 0; k < leaves_; ++k) slot_[leaves_ + k] = static_cast<std::int32_t>(k);
  rebuild();
}

void EventTree::settle_range(int lo, int hi) {
  for (std::size_t a = (leaves_ + lo) >> 2, b = (leaves_ + hi) >> 2; a != 0; a >>= 2, b >>= 2)
    for (std::size_t p = a; p <= b; ++p) summarize(p);
}

}  // namespace knudsen::engine
