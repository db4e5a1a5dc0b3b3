// The skeleton as a graph (thesis 3.1.5): end points (one neighbour), branch
// points (three or more; 8-adjacent branch pixels form one junction), the
// pixel chains between them and pure loops. Positions are crop pixels.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "satinflow/geometry.hpp"
#include "satinflow/image.hpp"
#include "satinflow/skeleton.hpp"

namespace satinflow {

struct SkeletonGraph {
    std::vector<SkeletonNode> nodes;
    std::vector<SkeletonChain> chains;
};

// The same graph with every node's and chain's pixels in shared arrays, as a
// build leaves it in its workspace: the pruning sweeps look at it and build
// it again without an allocation a node or a chain. Node k's pixels are
// node_pixels[first_pixel, first_pixel + pixel_count), its chains
// node_chains[first_chain, first_chain + chain_count); likewise a chain's.
struct FlatGraph {
    struct Node {
        NodeKind kind = NodeKind::end;
        int first_pixel = 0, pixel_count = 0;
        int first_chain = 0, chain_count = 0;
    };
    struct Chain {
        int from = -1, to = -1;  // -1: a pure loop
        int first_pixel = 0, pixel_count = 0;
        bool loop() const { return from < 0; }
    };
    std::vector<Node> nodes;
    std::vector<Chain> chains;
    std::vector<Pixel> node_pixels, chain_pixels;
    std::vector<int> chain_slots;  // per chain pixel: its slot in the workspace of the build
    std::vector<int> node_chains;

    std::span<const Pixel> pixels(const Node& n) const {
        return {node_pixels.data() + n.first_pixel, size_t(n.pixel_count)};
    }
    std::span<const Pixel> pixels(const Chain& c) const {
        return {chain_pixels.data() + c.first_pixel, size_t(c.pixel_count)};
    }
    std::span<const int> chains_of(const Node& n) const {
        return {node_chains.data() + n.first_chain, size_t(n.chain_count)};
    }
};

// The graph with a vector of pixels (and of chains) a node and a chain.
SkeletonGraph expand(const FlatGraph& g);

// What one build leaves for the next builds of the same shape (the pruning
// sweeps and the final graph): a rebuild after removals keeps the last
// build's slots and neighbours, and only drops the pixels that are gone,
// instead of scanning the raster again.
struct GraphWorkspace {
    std::vector<int32_t> pixels;  // per slot: the raster index (slots in raster order)
    std::vector<Pixel> where;     // and the coordinates
    // Per slot: the slots of its neighbours in direction order (E, NE, N,
    // NW, W, SW, S, SE; -1 for none), two of them (-1 for fewer), their
    // number, and whether its pixel is still set.
    std::vector<std::array<int32_t, 8>> neighbours;
    std::vector<std::array<int32_t, 2>> two;
    std::vector<uint8_t> degree;
    std::vector<uint8_t> alive;
    bool has_pixels = false;  // whether a graph was built with this workspace
    FlatGraph graph;          // the last graph built
    // A build's scratch.
    std::vector<int> gone, changed, node_slot, stack, members, node_slots, node_first, order, starts;
    std::vector<uint8_t> visited_slot;
    std::vector<std::pair<int, int>> keyed;
    std::vector<FlatGraph::Node> found;
};

// Pixels removed since the last build: by their slot in it (as in
// FlatGraph::chain_slots) or by raster index; others may be among them.
struct RemovedPixels {
    std::vector<int> slots;
    std::vector<int32_t> indices;
    void clear() {
        slots.clear();
        indices.clear();
    }
};

// `skeleton` must be thin (as made by thin_skeleton). An isolated pixel is an
// end node without chains. `only_removed`: pixels were only removed since the
// last graph built with this workspace (as pruning does), so only that
// graph's pixels are looked at, not the whole raster; a workspace that has
// built no graph yet scans the raster. `removed` (with only_removed,
// optional): every pixel removed since, which spares looking at every slot's
// pixel. The graph is left in workspace.graph.
void build_flat_graph(const Mask& skeleton, GraphWorkspace& workspace, bool only_removed = false,
                      const RemovedPixels* removed = nullptr);

// The same, expanded (nodes and chains with their own vectors).
SkeletonGraph build_skeleton_graph(const Mask& skeleton, GraphWorkspace* workspace = nullptr,
                                   bool only_removed = false);

}  // namespace satinflow
