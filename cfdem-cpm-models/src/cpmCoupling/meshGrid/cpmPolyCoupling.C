/*---------------------------------------------------------------------------*\
    CFD-CPM: the coupling on any OpenFOAM mesh (see cpmPolyCoupling.H).
\*---------------------------------------------------------------------------*/
#include "cpmPolyCoupling.H"
#include "processorPolyPatch.H"

#include <algorithm>
#include <limits>
#include <cmath>
#include <sstream>

namespace
{
// per atom sent: position (3), radius, its index on the sender, then its values
constexpr int kAtomHead = 5;

bool boxHolds(const double* box, const double* x, double grow)
{
    for (int d = 0; d < 3; ++d)
    {
        if (!(x[d] >= box[d] - grow && x[d] <= box[3 + d] + grow)) return false;
    }
    return true;
}

// One round of messages: sendBuffers[q] to rank q, what each rank sent here
// into received (concatenated in rank order), with its per-rank counts
void exchange
(
    MPI_Comm comm, const std::vector<std::vector<double>>& sendBuffers,
    std::vector<double>& received, std::vector<int>& receivedCounts
)
{
    const int nProcs = int(sendBuffers.size());   // several ranks: one rank maps without messages
    std::vector<int> sendCounts(nProcs), sendOffsets(nProcs), recvOffsets(nProcs);
    receivedCounts.assign(nProcs, 0);
    std::vector<double> flat;
    for (int q = 0; q < nProcs; ++q)
    {
        sendCounts[q] = int(sendBuffers[q].size());
        sendOffsets[q] = int(flat.size());
        flat.insert(flat.end(), sendBuffers[q].begin(), sendBuffers[q].end());
    }
    MPI_Alltoall(sendCounts.data(), 1, MPI_INT, receivedCounts.data(), 1, MPI_INT, comm);
    int total = 0;
    for (int q = 0; q < nProcs; ++q)
    {
        recvOffsets[q] = total;
        total += receivedCounts[q];
    }
    received.resize(std::size_t(total));
    MPI_Alltoallv
    (
        flat.data(), sendCounts.data(), sendOffsets.data(), MPI_DOUBLE,
        received.data(), receivedCounts.data(), recvOffsets.data(), MPI_DOUBLE, comm
    );
}
}


cpm::PolyMeshData Foam::cpmPolyCoupling::dataOf(const fvMesh& mesh)
{
    cpm::PolyMeshData data;
    const pointField& points = mesh.points();
    data.points.reserve(3*points.size());
    for (const point& p : points) data.points.insert(data.points.end(), {p.x(), p.y(), p.z()});
    const faceList& faces = mesh.faces();
    data.faceStart.reserve(faces.size() + 1);
    data.faceStart.push_back(0);
    for (const face& f : faces)
    {
        for (const label p : f) data.facePoints.push_back(p);
        data.faceStart.push_back(std::int64_t(data.facePoints.size()));
    }
    data.owner.assign(mesh.faceOwner().begin(), mesh.faceOwner().end());
    data.neighbour.assign(mesh.faceNeighbour().begin(), mesh.faceNeighbour().end());
    return data;
}


Foam::cpmPolyCoupling::cpmPolyCoupling(const fvMesh& mesh, const word& model)
:
    mesh_(mesh),
    cells_(dataOf(mesh)),
    parts_(Parts::Divided),
    comm_(MPI_COMM_NULL)
{
    if (model == "centre") parts_ = Parts::Centre;
    else if (model != "divided")
    {
        FatalErrorInFunction
            << "voidFractionModel " << model << " does not run on the general path of any mesh, which this"
            << " coupling takes: use centre or divided (CFDEM's models; trilinear needs the uniform grid's"
            << " fast path)" << exit(FatalError);
    }
    processorFace_.assign(cells_.numFaces() - cells_.numInternalFaces(), 0);
    for (const polyPatch& patch : mesh.boundaryMesh())
    {
        if (!isA<processorPolyPatch>(patch)) continue;
        for (label f = 0; f < patch.size(); ++f) processorFace_[patch.start() + f - mesh.nInternalFaces()] = 1;
    }
    const double mine[6] =
        {cells_.lo()[0], cells_.lo()[1], cells_.lo()[2], cells_.hi()[0], cells_.hi()[1], cells_.hi()[2]};
    if (Pstream::parRun())
    {
        MPI_Comm_dup(MPI_COMM_WORLD, &comm_);
        int nProcs = 1;
        MPI_Comm_size(comm_, &nProcs);
        rankBoxes_.resize(6*std::size_t(nProcs));
        MPI_Allgather(mine, 6, MPI_DOUBLE, rankBoxes_.data(), 6, MPI_DOUBLE, comm_);
    }
    else
    {
        rankBoxes_.assign(mine, mine + 6);
    }
}


Foam::cpmPolyCoupling::~cpmPolyCoupling()
{
    int finalized = 0;
    MPI_Finalized(&finalized);
    if (comm_ != MPI_COMM_NULL && !finalized) MPI_Comm_free(&comm_);
}


// Part m of a particle of radius r at x: x + r/2 (m%3 - 1, m/3%3 - 1, m/9 - 1)
// (divided), or the centre itself (centre: one part)
void Foam::cpmPolyCoupling::partPosition(const double* x, double r, int m, double* p) const
{
    const double a = parts_ == Parts::Centre ? 0.0 : 0.5*r;
    p[0] = x[0] + a*(m % 3 - 1);
    p[1] = x[1] + a*((m/3) % 3 - 1);
    p[2] = x[2] + a*(m/9 - 1);
}


// This rank's cell of each part of a particle at x of radius r centred in
// `centre` (-1: in none of this rank's cells), or -1 per part. Parts within
// the centre cell's inside depth are in it by the same face-plane test, so
// most particles of a mesh coarser than them need no search at all.
void Foam::cpmPolyCoupling::locateParts(const double* x, double r, long centre, long* partCell) const
{
    if (parts_ == Parts::Centre)
    {
        partCell[0] = centre;
        return;
    }
    // The centre's distances d_f to its cell's face planes (insideDepth is
    // -max d_f, the same sums). A part whose every d_f + (r/2) s . n_f is
    // <= 0 is in that cell: the face-plane test accepts up to 1e-9 of the
    // cell's size, far above the rounding of either sum, so the shortcut
    // gives walk()'s answer.
    constexpr std::size_t kMaxFaces = 32;
    const std::size_t nFaces = centre >= 0 ? cells_.numCellFaces(std::size_t(centre)) : 0;
    const bool bounded = centre >= 0 && nFaces <= kMaxFaces;
    double d[kMaxFaces], an[kMaxFaces][3];
    double depth = centre >= 0 && !bounded ? cells_.insideDepth(std::size_t(centre), x) : 0.0;
    if (bounded)
    {
        const double* planes = cells_.cellPlanes(std::size_t(centre));
        double worst = -std::numeric_limits<double>::max();
        for (std::size_t f = 0; f < nFaces; ++f)
        {
            const double* n = planes + 4*f;
            d[f] = n[0]*x[0] + n[1]*x[1] + n[2]*x[2] - n[3];
            worst = std::max(worst, d[f]);
            for (int a = 0; a < 3; ++a) an[f][a] = 0.5*r*n[a];
        }
        depth = -worst;
    }
    const bool allInCentre = centre >= 0 && depth >= std::sqrt(3.0)*0.5*r*(1 + 1e-12);
    for (int part = 0; part < 27; ++part)
    {
        if (allInCentre || part == 13)
        {
            partCell[part] = centre;
            continue;
        }
        if (bounded)   // (not allInCentre here)
        {
            const int s0 = part % 3 - 1, s1 = (part/3) % 3 - 1, s2 = part/9 - 1;
            bool inside = true;
            for (std::size_t f = 0; f < nFaces && inside; ++f)
                inside = d[f] + (s0*an[f][0] + s1*an[f][1] + s2*an[f][2]) <= 0.0;
            if (inside)
            {
                partCell[part] = centre;
                continue;
            }
        }
        double p[3];
        partPosition(x, r, part, p);
        partCell[part] = cells_.cellOf(p, centre);
    }
}


// The exact mapping takes three rounds of messages. (1) Each atom goes to
// the ranks whose cells' box, grown by its radius, holds it; each finds its
// own cells of the atom's centre and parts. (2) They tell the sender which
// they hold. (3) The sender gives each part to one rank (the first that
// holds it: a part on a shared face is mapped once), and the parts that no
// rank holds (beyond a wall) to the rank of the centre's cell, or, with the
// centre in no cell, maps nothing (CFDEM's divided). The receivers then add
// them up. No assumption on the domain's shape: the volume is conserved to
// round-off on any mesh and decomposition (cpmCouplingCheck -checkPolyMapping).
void Foam::cpmPolyCoupling::map
(
    cpm::ConstVec3View x, cpm::ConstScalarView radii, const double* values, int ncomp,
    std::vector<double>& ownerSums
)
{
    if (comm_ == MPI_COMM_NULL)
    {
        mapOnOneRank(x, radii, values, ncomp, ownerSums);
        return;
    }
    const int nProcs = int(rankBoxes_.size()/6);
    const int nParts = parts_ == Parts::Centre ? 1 : 27;
    const int record = kAtomHead + ncomp;
    std::vector<std::vector<double>> send(nProcs);
    for (std::size_t i = 0; i < x.size(); ++i)
    {
        for (int q = 0; q < nProcs; ++q)
        {
            if (!boxHolds(&rankBoxes_[6*std::size_t(q)], x.at(i), radii[i])) continue;
            std::vector<double>& out = send[q];
            out.insert(out.end(), x.at(i), x.at(i) + 3);
            out.push_back(radii[i]);
            out.push_back(double(i));
            out.insert(out.end(), values + std::size_t(ncomp)*i, values + std::size_t(ncomp)*(i + 1));
        }
    }
    exchange(comm_, send, received_, recvCounts_);   // round 1
    int me = 0;
    MPI_Comm_rank(comm_, &me);
    hint_.resize(x.size(), -1);

    const std::size_t nReceived = received_.size()/std::size_t(record);
    fromRank_.resize(nReceived);
    fromIndex_.resize(nReceived);
    centreCell_.resize(nReceived);
    partCell_.resize(27*nReceived);
    for (auto& out : send) out.clear();
    std::size_t k = 0;
    for (int q = 0; q < nProcs; ++q)
    {
        for (int m = 0; m < recvCounts_[q]/record; ++m, ++k)
        {
            const double* in = &received_[k*std::size_t(record)];
            const std::int64_t index = std::int64_t(in[4]);
            const long centre = cells_.cellOf(in, q == me ? hint_[std::size_t(index)] : -1);
            if (q == me) hint_[std::size_t(index)] = centre;
            fromRank_[k] = q;
            fromIndex_[k] = index;
            centreCell_[k] = centre;
            double held = 0;   // bit m: part m is in one of this rank's cells
            locateParts(in, in[3], centre, &partCell_[27*k]);
            for (int part = 0; part < nParts; ++part)
            {
                if (partCell_[27*k + part] >= 0) held += double(1L << part);
            }
            send[q].insert(send[q].end(), {double(index), double(k), held, centre >= 0 ? 1.0 : 0.0});
        }
    }
    std::vector<double> replies;
    std::vector<int> counts;
    exchange(comm_, send, replies, counts);   // round 2: what each rank holds

    // the sender's choice: per atom, the rank of each part and of the centre
    std::vector<int> partRank(std::size_t(nParts)*x.size(), -1), centreRank(x.size(), -1);
    std::vector<std::int64_t> centreRecord(x.size(), -1);
    struct Claim { int rank; std::int64_t record, atom; long held; };
    std::vector<Claim> claims;
    std::size_t r = 0;
    for (int q = 0; q < nProcs; ++q)
    {
        for (int m = 0; m < counts[q]/4; ++m, r += 4)
        {
            const Claim c{q, std::int64_t(replies[r + 1]), std::int64_t(replies[r]), long(replies[r + 2])};
            claims.push_back(c);
            for (int part = 0; part < nParts; ++part)
            {
                int& owner = partRank[std::size_t(nParts)*c.atom + part];
                if ((c.held >> part & 1) && owner < 0) owner = q;
            }
            if (replies[r + 3] > 0 && centreRank[c.atom] < 0)
            {
                centreRank[c.atom] = q;
                centreRecord[c.atom] = c.record;
            }
        }
    }
    for (auto& out : send) out.clear();
    for (const Claim& c : claims)
    {
        if (centreRank[c.atom] < 0) continue;   // centred in no cell: counted, not mapped
        double mine = 0, beyondWall = 0;
        for (int part = 0; part < nParts; ++part)
        {
            const int owner = partRank[std::size_t(nParts)*c.atom + part];
            if (owner == c.rank) mine += double(1L << part);
            if (owner < 0 && centreRank[c.atom] == c.rank) beyondWall += 1;
        }
        const bool centreHere = centreRank[c.atom] == c.rank && centreRecord[c.atom] == c.record;
        send[c.rank].insert(send[c.rank].end(), {double(c.record), mine, beyondWall, centreHere ? 1.0 : 0.0});
    }
    std::vector<double> orders;
    exchange(comm_, send, orders, counts);   // round 3: what each rank maps

    ownerSums.assign(std::size_t(ncomp)*cells_.numCells(), 0.0);
    std::fill(centreCell_.begin(), centreCell_.end(), -1);   // from here: -1 unless this rank answers the gas
    const double share = 1.0/nParts;
    for (std::size_t o = 0; o + 4 <= orders.size(); o += 4)
    {
        const std::size_t rec = std::size_t(orders[o]);
        const long mine = long(orders[o + 1]);
        const double* v = &received_[rec*std::size_t(record) + kAtomHead];
        auto add = [&](long cell, double weight)
        {
            for (int c = 0; c < ncomp; ++c) ownerSums[std::size_t(ncomp)*cell + c] += weight*v[c];
        };
        for (int part = 0; part < nParts; ++part)
        {
            if (mine >> part & 1) add(partCell_[27*rec + part], share);
        }
        if (orders[o + 3] > 0)
        {
            const long centre = partCell_[27*rec + (nParts == 1 ? 0 : 13)];
            centreCell_[rec] = centre;
            if (orders[o + 2] > 0) add(centre, share*orders[o + 2]);   // parts beyond a wall (CFDEM)
        }
    }
}


// One rank: the three rounds of map() with no messages, in the same order
// of additions (so the same sums to the last bit as the general code on
// one rank would give), and no per-step buffers
void Foam::cpmPolyCoupling::mapOnOneRank
(
    cpm::ConstVec3View x, cpm::ConstScalarView radii, const double* values, int ncomp,
    std::vector<double>& ownerSums
)
{
    const int nParts = parts_ == Parts::Centre ? 1 : 27;
    const double share = 1.0/nParts;
    hint_.resize(x.size(), -1);
    fromRank_.assign(x.size(), 0);
    fromIndex_.resize(x.size());
    centreCell_.resize(x.size());
    ownerSums.assign(std::size_t(ncomp)*cells_.numCells(), 0.0);
    for (std::size_t i = 0; i < x.size(); ++i)
    {
        const double* at = x.at(i);
        const long centre = cells_.cellOf(at, hint_[i]);
        hint_[i] = centre;
        fromIndex_[i] = std::int64_t(i);
        centreCell_[i] = centre;
        if (centre < 0) continue;   // counted, not mapped
        const double* v = values + std::size_t(ncomp)*i;
        auto add = [&](long cell, double weight)
        {
            for (int c = 0; c < ncomp; ++c) ownerSums[std::size_t(ncomp)*cell + c] += weight*v[c];
        };
        long partCell[27];
        locateParts(at, radii[i], centre, partCell);
        double beyondWall = 0;
        for (int part = 0; part < nParts; ++part)
        {
            if (partCell[part] >= 0) add(partCell[part], share);
            else beyondWall += 1;
        }
        if (beyondWall > 0) add(centre, share*beyondWall);   // parts beyond a wall (CFDEM)
    }
}


Foam::label Foam::cpmPolyCoupling::gasAtParticles
(
    const double* gasLocal, int ncomp, std::size_t atoms, double* perAtom
)
{
    if (comm_ == MPI_COMM_NULL)   // each atom's own centre cell, from mapOnOneRank
    {
        label outside = 0;
        for (std::size_t i = 0; i < atoms; ++i)
        {
            const long c = i < centreCell_.size() ? centreCell_[i] : -1;
            if (c < 0)
            {
                std::fill(perAtom + std::size_t(ncomp)*i, perAtom + std::size_t(ncomp)*(i + 1), 0.0);
                ++outside;
                continue;
            }
            std::copy_n(gasLocal + std::size_t(ncomp)*std::size_t(c), ncomp, perAtom + std::size_t(ncomp)*i);
        }
        return outside;
    }
    const int nProcs = int(rankBoxes_.size()/6);
    std::vector<std::vector<double>> send(nProcs);
    for (std::size_t k = 0; k < centreCell_.size(); ++k)
    {
        if (centreCell_[k] < 0) continue;
        std::vector<double>& out = send[fromRank_[k]];
        out.push_back(double(fromIndex_[k]));
        const double* g = gasLocal + std::size_t(ncomp)*std::size_t(centreCell_[k]);
        out.insert(out.end(), g, g + ncomp);
    }
    std::vector<double> received;
    std::vector<int> counts;
    exchange(comm_, send, received, counts);
    std::fill(perAtom, perAtom + std::size_t(ncomp)*atoms, 0.0);
    std::vector<char> found(atoms, 0);
    for (std::size_t r = 0; r + ncomp < received.size() + 1; r += std::size_t(ncomp) + 1)
    {
        const std::size_t i = std::size_t(received[r]);
        if (i >= atoms || found[i]) continue;   // a cell on a shared face: the first rank's
        found[i] = 1;
        std::copy(&received[r + 1], &received[r + 1] + ncomp, perAtom + std::size_t(ncomp)*i);
    }
    return label(std::count(found.begin(), found.end(), 0));
}


std::string Foam::cpmPolyCoupling::summary() const
{
    std::ostringstream s;
    s << returnReduce(label(cells_.numCells()), sumOp<label>()) << " polyhedral cells ("
      << (parts_ == Parts::Centre ? "centre" : "divided") << " void fraction, the gas at a particle from its"
      << " cell), " << rankBoxes_.size()/6 << " rank(s)";
    return s.str();
}
