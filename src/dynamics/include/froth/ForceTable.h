// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// froth dynamics — the table of force models (method.md §4): for each model
// its name, the coefficients and choices it reads (their keywords, the
// Parameters field each sets, the range it must lie in), when it applies and
// its kernel.  The dispatcher (computeForces), Parameters::validate, the
// function object's dictionary, its keyword check and its log all read this
// table: a new force is its kernel, its row here and its test.
#pragma once

#include <string>
#include <vector>

#include "froth/Forces.h"

namespace froth {

/// A number of a force model: keyword (in the model's entry), the
/// Parameters field and its name (what validate() and InvalidInput call
/// it), the range [lo, hi] (lo excluded if positive), and whether zero
/// switches the model off (its strength).
struct ForceCoefficient
{
    const char* keyword;
    const char* parameter;
    Scalar Parameters::*field;
    Scalar lo, hi;
    bool positive;
    bool strength;
    const char* meaning;
};

/// A choice among names of a force model (an enumeration of Parameters).
struct ForceChoice
{
    const char* keyword;
    const char* parameter;
    std::vector<std::string> (*names)();
    std::string (*get)(const Parameters&);
    void (*set)(Parameters&, const std::string&); ///< throws InvalidInput naming the parameter
};

struct ForceModel
{
    const char* name;
    std::vector<ForceCoefficient> coefficients;
    std::vector<ForceChoice> choices;
    /// A model without a strength (buoyancy, gravity) is switched by a flag.
    bool Parameters::*flag;
    bool needsLiquid, needsSolid;
    void (*add)(const ForceInput&, ForceAccumulator&);
    const char* description;

    /// Configured: its flag set, or a strength > 0.
    bool enabled(const Parameters& p) const;
    /// Evaluated in a step with these samples: enabled and its fields there.
    bool applies(const Parameters& p, const BubbleSamples& s) const;
    /// Switched off: flag cleared, strengths zero (other coefficients kept).
    void disable(Parameters& p) const;
    /// Throws InvalidInput naming the first coefficient out of its range.
    void check(const Parameters& p) const;
};

/// In the order of evaluation (pinning reads the force of all the others).
const std::vector<ForceModel>& forceModels();
/// nullptr if unknown.
const ForceModel* findForceModel(const std::string& name);
std::vector<std::string> forceModelNames();
/// Every model off (before those a dictionary lists are configured).
void disableAllForces(Parameters& p);

} // namespace froth
