// The renderer's offscreen framebuffers and shadow maps (internal to render/). A renderer
// keeps those of the last two sizes it drew with, so one that alternates between two sizes
// (the viewer: a reduced image while the view moves, the full one once it rests; a coarser
// shadow map while moving) allocates nothing after the first draw at each (issue 16: the
// earlier half-resolution attempt reallocated its target at every change of size and was
// no faster for it).
#pragma once

#include <string>
#include <vector>

#include "render/gl_object.h"

namespace render {

// colour (RGBA8), linear depth (R32F) and instance ids (R32UI) with a depth buffer; with
// colour_only, the colour and the depth buffer alone (for a window that blits the image and
// never reads depth or ids back: the rasterizer writes a third of the bytes)
struct OffscreenTarget {
  GlFramebuffer fbo;
  GlTexture colour, depth, id;
  GlRenderbuffer depth_rb;
  int width = 0, height = 0;
  bool colour_only = false;
};

// a depth texture with comparison sampling, and what it was last drawn from (the casters'
// meshes and model matrices, the light): a draw of an unchanged scene reuses it
struct ShadowMap {
  GlFramebuffer fbo;
  GlTexture texture;
  int size = 0;
  std::vector<float> drawn_from;
};

// throw RenderError naming the size (and, for the shadow map, the context's limit); nothing
// stays allocated in the context when they throw
OffscreenTarget make_offscreen_target(int width, int height, bool colour_only);
ShadowMap make_shadow_map(int size);

// how many of each a renderer keeps (the most recently used)
inline constexpr std::size_t kKeptSizes = 2;

// the entry `match` accepts, moved to the front; else make() put there, the least recently
// used dropped beyond kKeptSizes; ++*made for each one made
template <class T, class Match, class Make>
T& front_of(std::vector<T>& kept, Match match, Make make, int* made) {
  for (std::size_t i = 0; i < kept.size(); ++i)
    if (match(kept[i])) {
      if (i > 0) {
        T t = std::move(kept[i]);
        kept.erase(kept.begin() + static_cast<std::ptrdiff_t>(i));
        kept.insert(kept.begin(), std::move(t));
      }
      return kept.front();
    }
  T t = make();  // may throw: the kept ones stay as they were
  ++*made;
  kept.insert(kept.begin(), std::move(t));
  if (kept.size() > kKeptSizes) kept.pop_back();
  return kept.front();
}

}  // namespace render
