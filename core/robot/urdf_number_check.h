// The numbers of a URDF, checked where tinyxml2 still knows their line: urdfdom rejects a
// malformed or missing number without saying where, reads "nan" into a limit that no comparison
// then catches, and a NaN or infinite origin or mass would only show as a robot exploding in ODE.
#pragma once

#include <string>
#include <vector>

namespace tinyxml2 {
class XMLElement;
}

namespace sg {

// Throws InputError(file_label, line, reason) for the first attribute of a link or joint, in
// document order, that urdfdom reads as numbers (origin xyz/rpy, axis xyz, limit, mass,
// inertia, collision and visual sizes, dynamics) and that is missing where urdfdom requires it
// or is not that many finite numbers; for a negative mass; for an <inertial> without <mass> or
// <inertia>. Only where urdfdom reads those elements (a <mass> under <inertial>, a <box> under
// <geometry>, ...): one elsewhere, which urdfdom and its check_urdf ignore, is returned as a
// warning "file:line: link 'x': <mass> in <link> is not where URDF reads it; ignored".
std::vector<std::string> check_urdf_numbers(const tinyxml2::XMLElement& robot,
                                            const std::string& file_label);

}  // namespace sg
