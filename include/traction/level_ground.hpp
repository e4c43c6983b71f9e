#pragma once
// The Ground a level paints: "which surface is at this point" behind a uniform
// grid, so a query costs about the same with 10 regions or 10,000.
//
// The grid spans the regions' bounding box. Each cell lists, topmost first, the
// regions that overlap it, and ends with the answer for a point that none of
// them contains: the first region that covers the whole cell, or the default
// surface. A cell whose answer needs no shape test at all (covered by its
// topmost region, or touched by none) stores that answer itself. A query
// finds its cell, tests the few listed shapes in paint order and stops at the
// first hit. No allocation per query.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "traction/ground.hpp"
#include "traction/level.hpp"
#include "traction/level_geometry.hpp"

namespace traction {

class LevelGround final : public Ground {
public:
    /// Copies the level's surfaces and regions; the level itself may go away.
    /// The level should be valid (validateLevel); a region's surface index out
    /// of range throws std::invalid_argument.
    explicit LevelGround(const LevelDef& level);

    GroundSample sample(Vec2 world_point) const override;

    /// The same answer without the grid: every region tested from the top.
    /// For tests (it is the definition sample() must agree with) and the
    /// benchmark's baseline.
    GroundSample sampleWithoutIndex(Vec2 world_point) const;

    /// The surfaces a sample points at (the level's, in its order); a
    /// sample's pointer stays valid as long as this LevelGround.
    const std::vector<SurfaceDef>& surfaces() const { return surfaces_; }

    /// The grid's shape, for tools and tuning.
    struct GridStats {
        int columns = 0, rows = 0;
        double cell_size = 0.0;          ///< m
        std::size_t direct_cells = 0;    ///< cells answered without a shape test
        std::size_t listed_entries = 0;  ///< region entries over all listed cells
        std::size_t max_list = 0;        ///< most shapes a query may test
        /// Most polygon points one query may test (a circle or a rect counts
        /// 1): the cost of the dearest sample, which limits::kMaxSamplePoints
        /// bounds; where (the centre of that cell) and which region there has
        /// the most points (-1 when no cell is listed).
        std::size_t max_sample_points = 0;
        Vec2 max_sample_at;
        int max_sample_region = -1;
    };
    GridStats gridStats() const { return stats_; }

private:
    // A region compiled for fast tests, one 64-byte cache line each: a query
    // on a listed cell reads one line per region it tests (plus the points
    // of a polygon).
    struct alignas(64) Region {
        ShapeKind kind = ShapeKind::Polygon;
        std::uint32_t first = 0, count = 0;  // polygon: its points in vertices_
        Vec2 a;  // polygon: bounding box min; circle and rect: centre, m
        Vec2 b;  // polygon: bounding box max; rect: unit x axis
        Vec2 c;  // circle: {r², unused}, m²; rect: half extents, m
    };

    // What a sample reports for an answer: answer 0 is the default surface,
    // answer i + 1 region i. Kept apart from Region and small (8 bytes), so a
    // query answered by its cell alone touches little memory.
    struct Paint {
        std::uint32_t surface = 0;  // index into surfaces_
        std::uint32_t slope = 0;    // 0 level, else index + 1 into slopes_
    };
    struct Slope {
        double grade_rad = 0.0;
        Vec2 downhill{0.0, -1.0};
    };

    bool contains(const Region& r, Vec2 p) const;
    GroundSample answer(std::uint32_t index) const;
    void buildGrid(const std::vector<std::vector<Vec2>>& outlines, const std::vector<Aabb>& boxes);

    std::vector<SurfaceDef> surfaces_;
    std::vector<Region> regions_;
    std::vector<Vec2> vertices_;
    std::vector<Paint> paints_;  // size regions + 1
    std::vector<Slope> slopes_;

    // Grid: cells_[row * columns + column] is either kDirect | answer, or the
    // offset of the cell's list in entries_. A list holds region indices to
    // test in order and ends with kDirect | answer.
    static constexpr std::uint32_t kDirect = 0x80000000u;
    Vec2 origin_;
    double inv_cell_ = 1.0;  // 1 / cell size, 1/m
    int columns_ = 0, rows_ = 0;
    std::vector<std::uint32_t> cells_;
    std::vector<std::uint32_t> entries_;
    GridStats stats_;
};

}  // namespace traction
