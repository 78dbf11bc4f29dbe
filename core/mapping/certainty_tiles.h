// A sparse, unbounded 2D lattice of integer certainties stored as dense square tiles.
// Source: dsloc (storage for the registration reference of core/mapping/scan_registration.h).
#pragma once

#include <array>
#include <climits>
#include <cstdint>
#include <map>

namespace dsloc {

class CertaintyTiles {
 public:
  static constexpr int kTile = 64;             // cells per tile side
  static constexpr int kUnobserved = INT_MIN;  // a cell no beam has touched

  CertaintyTiles() = default;
  CertaintyTiles(const CertaintyTiles& o) : tiles_(o.tiles_) {}  // the cache points into o
  CertaintyTiles& operator=(const CertaintyTiles& o) {
    tiles_ = o.tiles_;
    last_ = nullptr;
    return *this;
  }

  // The certainty of cell (x, y), created as 0 when it was unobserved.
  int& At(int x, int y) {
    Tile& t = TileOf(x, y);
    int& c = t[Offset(x, y)];
    if (c == kUnobserved) c = 0;
    return c;
  }
  // kUnobserved when no beam touched the cell.
  int Get(int x, int y) const {
    const auto it = tiles_.find(TileKey(Floor(x), Floor(y)));
    return it == tiles_.end() ? kUnobserved : it->second[Offset(x, y)];
  }
  // Calls fn(x, y, certainty) for every observed cell in [x0, x1) x [y0, y1), tile by tile in
  // key order (deterministic).
  template <typename Fn>
  void ForEachIn(int x0, int y0, int x1, int y1, Fn fn) const {
    for (int ty = Floor(y0); ty <= Floor(y1 - 1); ++ty) {
      for (int tx = Floor(x0); tx <= Floor(x1 - 1); ++tx) {
        const auto it = tiles_.find(TileKey(tx, ty));
        if (it == tiles_.end()) continue;
        for (int j = 0; j < kTile; ++j) {
          const int y = ty * kTile + j;
          if (y < y0 || y >= y1) continue;
          for (int i = 0; i < kTile; ++i) {
            const int x = tx * kTile + i;
            const int c = it->second[static_cast<std::size_t>(j * kTile + i)];
            if (x >= x0 && x < x1 && c != kUnobserved) fn(x, y, c);
          }
        }
      }
    }
  }
  template <typename Fn>
  void ForEach(Fn fn) const {
    for (const auto& [key, tile] : tiles_) {
      const int tx = static_cast<int>(key >> 32), ty = static_cast<int>(key & 0xffffffff);
      for (int j = 0; j < kTile; ++j) {
        for (int i = 0; i < kTile; ++i) {
          const int c = tile[static_cast<std::size_t>(j * kTile + i)];
          if (c != kUnobserved) fn(tx * kTile + i, ty * kTile + j, c);
        }
      }
    }
  }
  std::size_t tiles() const { return tiles_.size(); }

 private:
  using Tile = std::array<int, kTile * kTile>;
  static int Floor(int v) { return v >= 0 ? v / kTile : -((-v + kTile - 1) / kTile); }
  static std::size_t Offset(int x, int y) {
    return static_cast<std::size_t>((y - Floor(y) * kTile) * kTile + (x - Floor(x) * kTile));
  }
  static std::int64_t TileKey(int tx, int ty) {
    return (static_cast<std::int64_t>(tx) << 32) | static_cast<std::uint32_t>(ty);
  }
  Tile& TileOf(int x, int y) {
    const std::int64_t key = TileKey(Floor(x), Floor(y));
    if (key != last_key_ || last_ == nullptr) {
      auto [it, inserted] = tiles_.try_emplace(key);
      if (inserted) it->second.fill(kUnobserved);
      last_key_ = key;
      last_ = &it->second;
    }
    return *last_;
  }
  std::map<std::int64_t, Tile> tiles_;
  std::int64_t last_key_ = 0;
  Tile* last_ = nullptr;  // the tile of the last At() (std::map nodes never move)
};

}  // namespace dsloc
