/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright froth authors
-------------------------------------------------------------------------------
    froth: the force models, read from the core's table.
\*---------------------------------------------------------------------------*/

#include "frothForce.H"
#include "frothKeywords.H"

#include <cmath>


Foam::frothForce::frothForce
(
    const froth::ForceModel& model,
    const dictionary& dict
)
:
    model_(model),
    dict_(dict)
{
    wordList known;
    for (const auto& c : model_.coefficients)
    {
        known.append(word(c.keyword));
    }
    for (const auto& c : model_.choices)
    {
        known.append(word(c.keyword));
    }
    checkFrothKeywords
    (
        dict_, known, "froth force '" + std::string(model_.name) + "'"
    );
}


Foam::autoPtr<Foam::frothForce> Foam::frothForce::New
(
    const word& modelType,
    const dictionary& dict
)
{
    const froth::ForceModel* m = froth::findForceModel(modelType);
    if (!m)
    {
        wordList names;
        for (const auto& n : froth::forceModelNames())
        {
            names.append(word(n));
        }
        FatalIOErrorInFunction(dict)
            << "Unknown froth force " << modelType << nl << nl
            << "Valid froth forces :" << nl << names << nl
            << exit(FatalIOError);
    }
    return autoPtr<frothForce>::New(*m, dict);
}


void Foam::frothForce::configure
(
    const froth::Parameters& d,
    froth::Parameters& p
) const
{
    if (model_.flag)
    {
        p.*(model_.flag) = true;
    }
    for (const auto& c : model_.coefficients)
    {
        const scalar v = dict_.getOrDefault<scalar>(c.keyword, d.*(c.field));
        const bool ok = std::isfinite(v) && (c.positive ? v > c.lo : v >= c.lo) && v <= c.hi;
        if (!ok)
        {
            OStringStream range;
            if (std::isfinite(c.hi))
            {
                range << "in " << (c.positive ? "(" : "[") << c.lo << ", " << c.hi << "]";
            }
            else
            {
                range << (c.positive ? "a finite number > " : "a finite number >= ") << c.lo;
            }
            FatalIOErrorInFunction(dict_)
                << "froth force '" << model_.name << "', keyword '"
                << c.keyword << "': must be " << range.str().c_str()
                << ", not " << v << nl << exit(FatalIOError);
        }
        p.*(c.field) = v;
    }
    for (const auto& c : model_.choices)
    {
        const word w = dict_.getOrDefault<word>(c.keyword, word(c.get(d)));
        try
        {
            c.set(p, w);
        }
        catch (const froth::InvalidInput&)
        {
            wordList names;
            for (const auto& n : c.names())
            {
                names.append(word(n));
            }
            FatalIOErrorInFunction(dict_)
                << "froth force '" << model_.name << "', keyword '"
                << c.keyword << "': unknown " << w << "; known: " << names
                << nl << exit(FatalIOError);
        }
    }
}


void Foam::frothForce::disableAll(froth::Parameters& p)
{
    froth::disableAllForces(p);
}


std::string Foam::frothForce::keywordOf(const std::string& parameter)
{
    for (const auto& m : froth::forceModels())
    {
        for (const auto& c : m.coefficients)
        {
            if (parameter == c.parameter)
            {
                return "forces." + std::string(m.name) + "." + c.keyword;
            }
        }
        for (const auto& c : m.choices)
        {
            if (parameter == c.parameter)
            {
                return "forces." + std::string(m.name) + "." + c.keyword;
            }
        }
    }
    return std::string();
}


void Foam::frothForce::log(Ostream& os, const froth::Parameters& p)
{
    for (const auto& m : froth::forceModels())
    {
        if (!m.enabled(p))
        {
            continue;
        }
        os << ' ' << m.name;
        const char* sep = "(";
        for (const auto& c : m.choices)
        {
            os << sep << c.keyword << ' ' << c.get(p).c_str();
            sep = ", ";
        }
        for (const auto& c : m.coefficients)
        {
            os << sep << c.keyword << ' ' << p.*(c.field);
            sep = ", ";
        }
        if (*sep == ',')
        {
            os << ')';
        }
    }
}


// ************************************************************************* //
