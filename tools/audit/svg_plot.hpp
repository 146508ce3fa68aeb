// Static inline SVG plots for the HTML report (no script draws them, so that
// the file renders the same in any browser, in a mail client or printed).
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <string_view>

namespace quatref::audit::svg {

// Geometry of every plot (CSS pixels), shared with the stylesheet.
inline constexpr int plot_width = 360;
inline constexpr int plot_height = 250;

// Two scatter plots of an OPERATION's samples, error (log10) against rotation
// angle: data-kind "angle-near-0" (angle <= pi/2, x = angle) and
// "angle-near-pi" (angle > pi/2, x = pi - angle), both on log10 x axes whose
// left edge holds x = 0. Both panels share one y range so that they compare.
// "" when the operation has no drawable samples.
std::string angle_plots(const nlohmann::json& operation, std::string_view library);

// The OPERATION's error histogram (data-kind "histogram"): one bar per count,
// bins of equal width labelled with their edges. "" when there is none.
std::string histogram_plot(const nlohmann::json& operation, std::string_view library);

}  // namespace quatref::audit::svg
