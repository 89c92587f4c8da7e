#pragma once
// The upscale pass's bilinear filter on the CPU (render/render_scale.h), for a software
// rasteriser only: there the smoothing pass has read the scene target back already
// (cpu_smoothing_pass.h), and on llvmpipe a full-window pass on the GPU costs by the window's
// pixel, sampler or not (about 11 ms of its threads' time at 1280×720 for a blit, 55 ms for the
// five-tap sharpening shader; docs/measurements/2026-12-21-low-render-scale.md). Here each output
// row is one blend of two input rows (vertical) and then one blend of two pixels per output pixel
// (horizontal), two 8-bit channels at a time in one 32-bit word.
//
// Sampling is GL_LINEAR's: output pixel o of n from an input of m takes the input at
// (o + ½)·m/n − ½, clamped to the edge texels. Weights are in 1/256ths.

#include <cstdint>
#include <vector>

#include "render/software/smoothing_filter.h"  // ImageView

namespace redline {

/// Rows [row0, row1) of `out` (out_w × out_h, RGBA8 words, row 0 at the bottom) as `in` scaled
/// up bilinearly to out_w × out_h. Input rows at and above `in_rows` read as `sky` (the smoothing
/// pass leaves the rows above the skyline as cleared). `row_scratch`: in.width words, reused.
void upscaleBilinearRows(ImageView in, int in_rows, std::uint32_t sky, std::uint32_t* out, int out_w, int out_h,
                         int row0, int row1, std::vector<std::uint32_t>& row_scratch);

/// Rows [row0, row1) of `out` (in's size) as `in` sharpened by upscale.frag's contrast-adaptive
/// sharpening, its lobe's amplitude from the five taps' luma ((r + 2g + b)/4) rather than per
/// channel: one square root and one division a pixel instead of three. `peak`: −1/mix(8, 5,
/// sharpness). A pixel whose taps' luma range is 2/255 or less is copied: the lobe would move it by
/// less than a level. Input rows at and above `in_rows` read as `sky`; `out`'s rows there are not
/// written.
void sharpenRows(ImageView in, int in_rows, std::uint32_t sky, std::uint32_t* out, int row0, int row1, float peak);

}  // namespace redline
