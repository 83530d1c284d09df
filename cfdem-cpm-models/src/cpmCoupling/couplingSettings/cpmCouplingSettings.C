/*---------------------------------------------------------------------------*\
    CFD-CPM: cpmCouplingSettings (see cpmCouplingSettings.H). The table of
    every keyword is docs/cfdem-keywords.md; keep the two in step.
\*---------------------------------------------------------------------------*/
#include "cpmCouplingSettings.H"
#include "dragModel.H"
#include "voidFractionModel.H"
#include "cpm/number_text.hpp"

#include <string>

namespace
{
using namespace Foam;

// Every message says where the table is.
void stop(const dictionary& dict, const std::string& what)
{
    FatalIOErrorInFunction(dict) << what.c_str() << " (docs/cfdem-keywords.md)" << exit(FatalIOError);
}

using cpm::numberText;

std::string joined(const wordList& names)
{
    std::string s;
    for (const word& n : names) s += (s.empty() ? "" : ", ") + n;
    return s;
}

// cpmFoam's own top-level keywords (docs/cpmFoam.md)
const wordList ownKeys
{
    "modelType", "particleMode", "dragModel", "explicitForces", "voidFractionModel", "dataExchangeModel",
    "minVoidfraction", "couplingInterval", "pressureDropPatches", "extrapolatedPressurePatches",
    "pressureGradientAtParticles", "solidsFractionAtWalls", "meshPath", "logInterval", "keepRestarts"
};

// CFDEM's selections whose values name what cpmFoam does anyway: value -> what it means here
struct SameAsCfdem
{
    const char* key;
    wordList values;
    const char* meaning;   // printed once, when the keyword is present
};
const SameAsCfdem sameAsCfdem[] =
{
    {"meshMotionModel", {"noMeshMotion"}, "the mesh does not move"},
    {"regionModel", {"allRegion"}, "the coupling covers the whole mesh"},
    {"IOModel", {"off", "basicIO", "sophIO"},
     "cpmFoam writes no particle fields into the time folders: the LIGGGHTS script's dumps are the particle output"},
    {"probeModel", {"off"}, "no particle probes"},
    {"averagingModel", {"dense"}, "U_s is the volume-weighted mean particle velocity of a cell, as CFDEM's dense"},
    {"clockModel", {"off", "standardClock"}, "the progress line of log.cpmFoam has the wall-time split"},
    {"smoothingModel", {"off"}, "no smoothing of the mapped fields"},
    {"locateModel", {"engine", "standard", "turboEngine", "turboEngineM2M", "uniformGrid", "engineSearch"},
     "the cell of a particle is the cell of the uniform grid that holds its centre, the one a mesh search finds"
     " (cpmCouplingCheck -checkLocate compares the two)"},
};

// Keys of a selected model's Props that name the solver's fields, with cpmFoam's names
struct FieldName { const char* key; const char* field; };
const FieldName fieldNames[] =
{
    {"velFieldName", "U"}, {"velocityFieldName", "U"}, {"voidfractionFieldName", "voidfraction"},
    {"pFieldName", "p"}, {"granVelFieldName", "Us"}, {"UsFieldName", "Us"}, {"densityFieldName", "rho"}
};

// Whether a key names a Props dictionary (CFDEM's <model>Props)
bool namesProps(const std::string& key)
{
    return key.size() > 5 && key.compare(key.size() - 5, 5, "Props") == 0;
}

// Whether a regular-expression key matches one of keys
bool matchesAny(const keyType& pattern, const wordList& keys)
{
    for (const word& k : keys) if (pattern.match(k)) return true;
    return false;
}

// The keys a selected model's Props may hold: own, the field names, the
// CFDEM switches
wordList validPropsKeys(const wordList& own)
{
    wordList valid(own);
    for (const FieldName& f : fieldNames) valid.append(word(f.key));
    valid.append(wordList{"interpolation", "verbose", "implForceDEM", "treatForceExplicit"});
    return valid;
}

// One key of a selected model's Props (read through props, which resolves a
// regular-expression key as the dictionary does)
void checkPropsKey(const dictionary& props, const word& model, const wordList& own, const word& key)
{
    if (own.found(key)) return;
    for (const FieldName& f : fieldNames)
    {
        if (key != f.key) continue;
        const word name(props.get<word>(key));
        if (name != f.field)
        {
            stop(props, model + "Props: " + key + " \"" + name + "\": cpmFoam's field is " + f.field
                 + " (its fields cannot be renamed)");
        }
        return;
    }
    if (key == "verbose") return;
    if (key == "interpolation")
    {
        props.get<bool>(key);   // either value: the log says what cpmFoam does (logInterpolationDefault)
        return;
    }
    if (key == "implForceDEM")
    {
        if (!props.get<bool>(key))
            stop(props, model + "Props: implForceDEM false: cpmFoam's drag is always implicit in the particle"
                 " step (LIGGGHTS' couple/cfd/force/implicit, or fix cpm); remove the entry");
        return;
    }
    if (key == "treatForceExplicit")
    {
        if (props.get<bool>(key))
            stop(props, model + "Props: treatForceExplicit true: cpmFoam couples the drag implicitly"
                 " (remove the entry)");
        return;
    }
    if (key == "minVoidFraction")
    {
        stop(props, model + "Props: minVoidFraction: the one voidfraction floor is minVoidfraction in"
             " couplingProperties (it floors the mapped voidfraction, and so the drag's)");
    }
    stop(props, model + "Props: unknown keyword " + key + "; valid: " + joined(validPropsKeys(own)));
}

// A selected model's Props: the field names must be cpmFoam's, the CFDEM
// switches must say what cpmFoam does, any other key must be in own. A
// regular-expression key stands for every valid key it matches.
void checkProps(const dictionary& props, const word& model, const wordList& own)
{
    for (const entry& e : props)
    {
        if (!e.keyword().isPattern())
        {
            checkPropsKey(props, model, own, e.keyword());
            continue;
        }
        const wordList valid(validPropsKeys(own));
        for (const word& key : valid)
        {
            if (e.keyword().match(key)) checkPropsKey(props, model, own, key);
        }
        if (!matchesAny(e.keyword(), valid))
        {
            stop(props, model + "Props: regular-expression key \"" + e.keyword() + "\" matches none of its"
                 " keywords (" + joined(valid) + ")");
        }
    }
}

// CFDEM's forces take the particle's cell value unless their Props say
// interpolation true (its default is false); cpmFoam always interpolates,
// and the log says so (docs/cfdem-keywords.md, "Props of a selected model")
void logInterpolationDefault(const dictionary& props, const word& model)
{
    if (props.found("interpolation") && props.get<bool>("interpolation")) return;
    Info<< "cpmCouplingSettings: " << model << "Props: interpolation "
        << (props.found("interpolation") ? "false" : "not given (CFDEM's default false)")
        << ": CFDEM takes the particle's cell value; cpmFoam interpolates the gas fields trilinearly to the particles"
        << endl;
}

// gradPForceProps, viscForceProps: CFDEM's switches of the explicit forces
// that say what cpmFoam does; the rest as any selected model's Props
void checkExplicitForceProps(const dictionary& props, const word& force)
{
    const word model(force + "Props");
    if (props.found("treatForceDEM") && !props.get<bool>("treatForceDEM"))
        stop(props, model + ": treatForceDEM false: the explicit forces act on the particles only (the gas has"
             " its own -eps_f grad p and div(eps_f tau)); remove the entry");
    if (props.found("useAddedMass") && props.get<scalar>("useAddedMass") != 0)
        stop(props, model + ": useAddedMass: cpmFoam has no added-mass force (remove the entry)");
    if (props.found("useU") && props.get<bool>("useU"))
        stop(props, model + ": useU true: gradPForce is -V grad p of the solver's p (remove the entry)");
    // treatForceExplicit: the explicit forces are explicit anyway; divTauFieldName names CFDEM's own field
    checkProps(props, force, wordList{"treatForceExplicit", "treatForceDEM", "useAddedMass", "useU", "divTauFieldName"});
}

// ArchimedesProps: CFDEM's gravityFieldName (the uniform field constant/<name>);
// treatForceDEM as CFDEM pairs it with the model: true in A (the particles
// only), false in B (the particles and, as the reaction, the gas)
void checkArchimedesProps(const dictionary& props, const word& modelType)
{
    if (props.found("twoDimensional"))
        stop(props, "ArchimedesProps: twoDimensional: cpmFoam's particles are spheres in 3D (remove the entry)");
    const bool modelA = modelType == "A";
    if (props.found("treatForceDEM") && props.get<bool>("treatForceDEM") != modelA)
        stop(props, std::string("ArchimedesProps: treatForceDEM ") + (modelA ? "false" : "true") + ": in Model "
             + modelType + " the buoyancy acts on the particles " + (modelA ? "only" : "and, as its reaction, on the"
             " gas") + " (CFDEM's usual pairing; the gas equation has no gravity); remove the entry");
    checkProps(props, "Archimedes", wordList{"gravityFieldName", "treatForceDEM", "treatForceExplicit"});
}

// fieldStoreProps: CFDEM stores copies of fields for post-processing; the
// fields cpmFoam has are written at every write time anyway
void checkFieldStore(const dictionary& props)
{
    const wordList written{"U", "p", "voidfraction", "Us", "Ksl", "phi"};
    wordList stored;
    for (const char* list : {"scalarFieldNames", "vectorFieldNames"})
    {
        if (!props.found(list)) continue;
        for (const word& name : props.get<wordList>(list))
        {
            if (!written.found(name))
                stop(props, "fieldStoreProps: " + std::string(list) + " " + name + ": cpmFoam has no field " + name
                     + "; it writes " + joined(written) + " at every write time");
            stored.append(name);
        }
    }
    checkProps(props, "fieldStore", wordList{"scalarFieldNames", "vectorFieldNames"});
    Info<< "cpmCouplingSettings: forceModels fieldStore: "
        << (stored.empty() ? std::string("no fields named") : joined(stored) + " written at every write time").c_str()
        << " (cpmFoam writes " << joined(written).c_str() << " anyway; fieldStore adds nothing)" << endl;
}

// gradPForce and viscForce are Model A's: Model B has the pressure gradient in
// the drag (K_i / eps_f), as CFDEM, which refuses them in B too
void checkExplicitForcesOfModel(const dictionary& in, const wordList& forces, const word& modelType)
{
    wordList modelAOnly;
    for (const word& f : forces) if (f != "Archimedes") modelAOnly.append(f);
    if (modelType == "B" && !modelAOnly.empty())
    {
        stop(in, "modelType B with " + joined(modelAOnly) + ": these are Model A's forces (Model B has the pressure"
             " gradient in the drag, K_i / eps_f); remove them, or use modelType A");
    }
}

// forceModels: one drag law, and the explicit forces gradPForce and viscForce
void translateForceModels(const dictionary& in, dictionary& out, const word& modelType)
{
    const wordList drags(dragModel::dictionaryConstructorTablePtr_->sortedToc());
    wordList explicitForces;
    if (!in.found("forceModels"))
    {
        // cpmFoam's default: Model A puts -V grad p on the particles, Model B none
        if (!in.found("explicitForces") && modelType == "A") explicitForces.append("gradPForce");
        if (!in.found("explicitForces")) out.set("explicitForces", explicitForces);
        return;
    }
    const wordList listed(in.get<wordList>("forceModels"));
    word drag;
    for (const word& name : listed)
    {
        if (drags.found(name))
        {
            if (!drag.empty()) stop(in, "forceModels: two drag laws, " + drag + " and " + name + ": keep one");
            drag = name;
        }
        else if (name == "gradPForce" || name == "viscForce")
        {
            explicitForces.append(name);
        }
        else if (name == "Archimedes")
        {
            // CFDEM's meaning: -rho_f V_i g on the particles; in Model A on them
            // only (its treatForceDEM true), in Model B on the gas too, as its
            // reaction (treatForceDEM false, CFDEM's usual B pairing; Zhou et
            // al. 2010, set II). The gas equation has no gravity, as
            // cfdemSolverPiso's, so grad p holds no hydrostatic part and
            // gradPForce no buoyancy
            explicitForces.append(name);
        }
        else if (name == "fieldStore")
        {
            checkFieldStore(in.subOrEmptyDict("fieldStoreProps"));
        }
        else if (name == "ArchimedesIB")
        {
            stop(in, "forceModels: ArchimedesIB is the immersed-boundary solvers' buoyancy; cpmFoam's is Archimedes"
                 " (Model A)");
        }
        else if (name == "noDrag")
        {
            stop(in, "forceModels: noDrag: cpmFoam couples through the drag; to decouple, run LIGGGHTS alone");
        }
        else
        {
            stop(in, "forceModels: " + name + " is a force model cpmFoam does not have; it has the drag laws "
                 + joined(drags) + ", the explicit forces gradPForce, viscForce (Model A), Archimedes and"
                 " fieldStore");
        }
    }
    if (drag.empty()) stop(in, "forceModels lists no drag law: add one of " + joined(drags));
    if (in.found("dragModel") && in.get<word>("dragModel") != drag)
    {
        stop(in, "dragModel " + in.get<word>("dragModel") + " and forceModels' " + drag + " disagree: keep one");
    }
    if (in.found("explicitForces")) stop(in, "explicitForces and forceModels: keep one");
    out.remove("forceModels");
    out.set("dragModel", drag);
    out.set("explicitForces", explicitForces);   // read() checks them against the model
    for (const word& f : explicitForces)
    {
        if (f == "Archimedes") checkArchimedesProps(in.subOrEmptyDict("ArchimedesProps"), modelType);
        else
        {
            const dictionary props(in.subOrEmptyDict(f + "Props"));
            checkExplicitForceProps(props, f);
            logInterpolationDefault(props, f);
        }
    }
    Info<< "cpmCouplingSettings: forceModels: dragModel " << drag << ", explicit forces "
        << (explicitForces.empty() ? std::string("none") : joined(explicitForces)).c_str() << endl;
}

void translateMomentumCoupling(const dictionary& in, dictionary& out)
{
    if (!in.found("momCoupleModels")) return;
    for (const word& name : in.get<wordList>("momCoupleModels"))
    {
        if (name != "implicitCouple")
        {
            stop(in, "momCoupleModels: " + name + ": cpmFoam couples the drag implicitly (-fvm::Sp(Ksl, U) in the gas,"
                 " implicit in the particle step): use (implicitCouple)");
        }
    }
    checkProps(in.subOrEmptyDict("implicitCoupleProps"), "implicitCouple", wordList());
    out.remove("momCoupleModels");
    Info<< "cpmCouplingSettings: momCoupleModels (implicitCouple): the drag is implicit in the gas"
        << " (-fvm::Sp(Ksl, U)) and in the particle step" << endl;
}

// dataExchangeModel twoWayMPI { liggghtsPath } is cpmFoam's liggghtsInProcess { liggghtsScript }
void translateDataExchange(const dictionary& in, dictionary& out)
{
    const word model(in.lookupOrDefault<word>("dataExchangeModel", "liggghtsInProcess"));
    if (model == "liggghtsInProcess")
    {
        checkProps(in.subOrEmptyDict("liggghtsInProcessProps"), model, wordList{"liggghtsScript"});
        return;
    }
    if (model != "twoWayMPI")
    {
        stop(in, "dataExchangeModel " + model + ": cpmFoam runs LIGGGHTS as a library in its own MPI processes,"
             " as CFDEM's twoWayMPI: use twoWayMPI (or liggghtsInProcess)");
    }
    const dictionary& props = in.subDict("twoWayMPIProps");
    checkProps(props, model, wordList{"liggghtsPath", "maxNumberOfParticles"});
    dictionary own;
    own.add("liggghtsScript", props.get<fileName>("liggghtsPath"));
    out.set("dataExchangeModel", word("liggghtsInProcess"));
    out.set("liggghtsInProcessProps", own);
    out.remove("twoWayMPIProps");
    Info<< "cpmCouplingSettings: dataExchangeModel twoWayMPI: LIGGGHTS in-process (liggghtsInProcess), script "
        << props.get<fileName>("liggghtsPath") << endl;
}

// CFDEM's alphaMin where a voidfraction model's Props do not give it
constexpr scalar cfdemAlphaMin = 0.1;

// the voidfraction model's Props: CFDEM's alphaMin is cpmFoam's minVoidfraction
void translateVoidFraction(const dictionary& in, dictionary& out)
{
    const word model(in.lookupOrDefault<word>("voidFractionModel", "trilinear"));
    // a model cpmFoam lacks: its selector lists the valid ones
    if (!voidFractionModel::dictionaryConstructorTablePtr_->found(model)) return;
    const dictionary props(in.subOrEmptyDict(model + "Props"));
    for (const char* unity : {"scaleUpVol", "weight", "porosity"})
    {
        if (props.found(unity) && props.get<scalar>(unity) != 1)
        {
            stop(props, model + "Props: " + unity + " " + numberText(props.get<scalar>(unity))
                 + ": cpmFoam maps each particle's own volume (only 1 is valid)");
        }
    }
    if (props.found("interpolation") && props.get<bool>("interpolation"))
    {
        stop(props, model + "Props: interpolation true: CFDEM's interpolated voidfraction field (which CFDEM"
             " itself says does not yet work); cpmFoam maps each particle's volume (remove the entry)");
    }
    checkProps(props, model, wordList{"alphaMin", "scaleUpVol", "weight", "porosity", "interpolation"});
    if (!props.found("alphaMin"))
    {
        // CFDEM's default for a Props without alphaMin; cpmFoam's own (no CFDEM
        // Props) is 0.3, which the log says where it applies (cpmParticleCloud)
        if (!in.found(model + "Props") || in.found("minVoidfraction")) return;
        out.set("minVoidfraction", cfdemAlphaMin);
        Info<< "cpmCouplingSettings: " << model << "Props has no alphaMin: CFDEM's default " << cfdemAlphaMin
            << " as minVoidfraction (the floor of the mapped voidfraction and the drag laws' clamp)" << endl;
        return;
    }
    const scalar alphaMin = props.get<scalar>("alphaMin");
    if (in.found("minVoidfraction") && in.get<scalar>("minVoidfraction") != alphaMin)
    {
        stop(in, "minVoidfraction " + numberText(in.get<scalar>("minVoidfraction")) + " and " + model
             + "Props' alphaMin " + numberText(alphaMin) + " are the same floor: keep one");
    }
    out.set("minVoidfraction", alphaMin);
    Info<< "cpmCouplingSettings: " << model << "Props alphaMin " << alphaMin << ": minVoidfraction (the floor of"
        << " the mapped voidfraction and the drag laws' clamp)" << endl;
}

// CFDEM selections that are what cpmFoam does anyway; any other value is
// a CFDEM model cpmFoam does not have
void translateSameAsCfdem(const dictionary& in, dictionary& out)
{
    for (const SameAsCfdem& s : sameAsCfdem)
    {
        if (!in.found(s.key)) continue;
        const word value(in.get<word>(s.key));
        if (!s.values.found(value))
        {
            stop(in, std::string(s.key) + " " + value + " is not available in cpmFoam: valid " + joined(s.values)
                 + " (" + s.meaning + ")");
        }
        if (value != "off") Info<< "cpmCouplingSettings: " << s.key << " " << value << ": " << s.meaning << endl;
        out.remove(s.key);
    }
    if (in.found("liggghtsCommandModels"))
    {
        for (const word& name : in.get<wordList>("liggghtsCommandModels"))
        {
            if (name != "runLiggghts")
                stop(in, "liggghtsCommandModels: " + name + ": cpmFoam only runs the particle steps (runLiggghts);"
                     " put other commands in the LIGGGHTS script");
        }
        out.remove("liggghtsCommandModels");
    }
    if (in.found("debug"))
    {
        Info<< "cpmCouplingSettings: debug " << (in.get<bool>("debug") ? "true" : "false") << ": cpmFoam has no"
            << " debug output; its progress line comes every logInterval coupling steps" << endl;
        out.remove("debug");
    }
    if (in.found("turbulenceModelType"))
    {
        Info<< "cpmCouplingSettings: turbulenceModelType: cpmFoam's gas is laminar" << endl;
        out.remove("turbulenceModelType");
    }
    if (in.found("checkPeriodicCells"))
    {
        if (in.get<bool>("checkPeriodicCells"))
            stop(in, "checkPeriodicCells true: the CPM grid has walls, not periodic faces");
        out.remove("checkPeriodicCells");
    }
}

// CFDEM's drag laws clamp an interpolated voidfraction (interpolation true in
// their Props) at a floor of their own, whatever the voidfraction model's
// alphaMin: KochHillDrag 0.4, DiFeliceDrag 0.3, GidaspowDrag 0.1 (release
// 2025-07-03). The drag model raises its eps_f clamp to the internal
// dragVoidfractionFloor (docs/cfdem-keywords.md, "Props of a selected model")
void translateInterpolatedDragFloor(const dictionary& dragProps, const word& drag, dictionary& out)
{
    if (!dragProps.lookupOrDefault<bool>("interpolation", false)) return;
    const scalar floor = drag == "KochHillDrag" ? 0.4 : drag == "DiFeliceDrag" ? 0.3 : drag == "GidaspowDrag" ? 0.1 : 0;
    const scalar minVoidfraction = out.lookupOrDefault<scalar>("minVoidfraction", cpm::DragParameters{}.minVoidFraction);
    if (floor <= minVoidfraction) return;
    out.set("dragVoidfractionFloor", floor);
    Info<< "cpmCouplingSettings: " << drag << "Props interpolation true: the drag clamps eps_f at " << floor
        << ", as CFDEM's " << drag << " clamps an interpolated voidfraction (the mapped voidfraction's"
        << " floor stays minVoidfraction " << minVoidfraction << ")" << endl;
}

// A regular-expression key whose alternatives all name Props dictionaries,
// as CFDEM's tutorials write "(engineProps|turboEngineProps)" { ... }
bool isPropsPattern(const std::string& pattern)
{
    std::string alternatives;
    for (const char c : pattern) if (c != '(' && c != ')') alternatives += c;
    std::size_t begin = 0;
    while (true)
    {
        const std::size_t end = alternatives.find('|', begin);
        const std::string one(alternatives.substr(begin, end == std::string::npos ? std::string::npos : end - begin));
        if (!namesProps(one)) return false;
        if (end == std::string::npos) return true;
        begin = end + 1;
    }
}

// Any key left must be cpmFoam's, or a Props dictionary (CFDEM files carry
// Props of models they do not select; those are not read)
void checkNothingUnknown(const dictionary& in)
{
    wordList cfdem{"forceModels", "momCoupleModels", "liggghtsCommandModels", "turbulenceModelType",
                   "checkPeriodicCells", "debug"};
    for (const SameAsCfdem& s : sameAsCfdem) cfdem.append(word(s.key));
    for (const entry& e : in)
    {
        const word& key = e.keyword();
        if (e.keyword().isPattern())
        {
            // OpenFOAM's lookups (get, found, subDict) match a regular-expression
            // key as the dictionary does; here it must stand for something read
            if (isPropsPattern(key) && e.isDict()) continue;
            if (matchesAny(e.keyword(), ownKeys) || matchesAny(e.keyword(), cfdem)) continue;
            stop(in, "regular-expression key \"" + key + "\" in couplingProperties matches none of cpmFoam's keywords"
                 " (" + joined(ownKeys) + ") nor CFDEM's it reads (" + joined(cfdem) + "), and is not a Props"
                 " dictionary");
        }
        if (ownKeys.found(key) || cfdem.found(key)) continue;
        if (e.isDict() && namesProps(key)) continue;
        if (key == "FoamFile") continue;
        stop(in, "unknown keyword " + key + " in couplingProperties; cpmFoam's keywords: " + joined(ownKeys)
             + "; CFDEM's it reads: " + joined(cfdem) + ", twoWayMPIProps and the models' Props");
    }
}
// The Props of a model of a family of which another is selected are not read
// (WenYuDragProps beside GidaspowDrag): said, as CFDEM users expect a typo or
// a half-switched model to be caught; other families' Props pass (CFDEM's
// tutorials carry those of models they do not select)
void warnUnreadProps(const dictionary& in, const word& family, const wordList& models, const word& selected)
{
    for (const word& model : models)
    {
        if (model == selected || !in.found(model + "Props")) continue;
        Info<< "cpmCouplingSettings: WARNING: " << model << "Props is not read: the " << family << " is " << selected
            << " (its Props would be " << selected << "Props)" << endl;
    }
}
// cpmFoam's own numbers that have a range (read by cpmParticleCloud with
// these defaults), whether given or set from CFDEM's alphaMin
void checkRanges(const dictionary& in, const dictionary& out)
{
    const label logInterval = out.lookupOrDefault<label>("logInterval", 10);
    if (!(logInterval > 0))
        stop(in, "logInterval " + std::to_string(logInterval) + " is not valid: the progress line comes every"
             " logInterval coupling steps, a positive count (default 10)");
    const scalar floor = out.lookupOrDefault<scalar>("minVoidfraction", 0.3);
    if (!(floor > 0 && floor < 1))
        stop(in, "minVoidfraction " + numberText(floor) + " (or the voidfraction model's alphaMin) is not valid:"
             " the floor of the mapped voidfraction lies between 0 and 1 (cpmFoam's default 0.3, CFDEM's"
             " alphaMin 0.1)");
}
} // namespace


Foam::dictionary Foam::cpmCouplingSettings::read(const dictionary& couplingProperties)
{
    const dictionary& in = couplingProperties;
    checkNothingUnknown(in);
    dictionary out(in);
    const word modelType(in.get<word>("modelType"));
    if (modelType == "Bfull")
    {
        stop(in, "modelType Bfull: cpmFoam has A and B (B puts the whole pressure gradient in the gas equation)");
    }
    translateForceModels(in, out, modelType);
    translateMomentumCoupling(in, out);
    translateDataExchange(in, out);
    translateVoidFraction(in, out);
    translateSameAsCfdem(in, out);
    const word drag(out.lookupOrDefault<word>("dragModel", "GidaspowDrag"));
    const dictionary dragProps(in.subOrEmptyDict(drag + "Props"));
    checkProps(dragProps, drag, wordList{"gidaspowSwitch", "wenYuReSwitch"});
    warnUnreadProps(in, "dragModel", dragModel::dictionaryConstructorTablePtr_->sortedToc(), drag);
    warnUnreadProps(in, "voidFractionModel", voidFractionModel::dictionaryConstructorTablePtr_->sortedToc(),
                    out.lookupOrDefault<word>("voidFractionModel", "trilinear"));
    if (in.found("forceModels")) logInterpolationDefault(dragProps, drag);
    translateInterpolatedDragFloor(dragProps, drag, out);
    const wordList forces(out.get<wordList>("explicitForces"));
    for (const word& f : forces)
    {
        if (f != "gradPForce" && f != "viscForce" && f != "Archimedes")
            stop(in, "explicitForces: " + f + " is not valid: gradPForce, viscForce, Archimedes");
    }
    checkExplicitForcesOfModel(in, forces, modelType);
    checkRanges(in, out);
    return out;
}


bool Foam::cpmCouplingSettings::hasExplicitForce(const dictionary& settings, const word& force)
{
    return settings.get<wordList>("explicitForces").found(force);
}
