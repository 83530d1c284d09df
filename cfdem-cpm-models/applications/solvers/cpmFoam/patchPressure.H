// cpmFoam: area-averaged pressure on a patch, extrapolated to the faces.
// With a fixed-velocity inlet the patch value of p is its cell value (zero
// normal gradient), which misses the pressure drop over the first half cell;
// here each face gets 1.5 p_P - 0.5 p_Q from its cell P and the next cell Q
// inward along the face normal (exact for a linear p on a uniform mesh).
namespace Foam
{

inline scalar extrapolatedPatchPressure(const fvMesh& mesh, const volScalarField& p, label patchi)
{
    const fvPatch& patch = mesh.boundary()[patchi];
    const labelUList& faceCells = patch.faceCells();
    const vectorField nf(patch.nf());
    const scalarField& magSf = patch.magSf();
    const surfaceVectorField& Sf = mesh.Sf();
    scalar sum = 0, area = 0;
    forAll(faceCells, i)
    {
        const label P = faceCells[i];
        label Q = -1;
        scalar best = 0.5;
        for (const label facei : mesh.cells()[P])
        {
            if (!mesh.isInternalFace(facei)) continue;
            const label other = mesh.owner()[facei] == P ? mesh.neighbour()[facei] : mesh.owner()[facei];
            // inward: the face of P opposite the patch face
            const scalar align = -(nf[i] & Sf[facei])/mag(Sf[facei])*(mesh.owner()[facei] == P ? 1 : -1);
            if (align > best) { best = align; Q = other; }
        }
        const scalar pFace = Q >= 0 ? 1.5*p[P] - 0.5*p[Q] : p[P];
        sum += magSf[i]*pFace;
        area += magSf[i];
    }
    reduce(sum, sumOp<scalar>());
    reduce(area, sumOp<scalar>());
    return area > 0 ? sum/area : 0;
}

} // End namespace Foam
