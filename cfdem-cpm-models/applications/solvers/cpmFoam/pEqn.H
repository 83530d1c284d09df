// cpmFoam: PISO pressure correction for the volume-averaged continuity
// d(eps_f)/dt + div(eps_f u_f) = 0 (docs/model.md section 2).
{
    const volScalarField rAU(1.0/UEqn.A());
    const surfaceScalarField rAUf(fvc::interpolate(rAU));
    volVectorField HbyA(constrainHbyA(rAU*UEqn.H(), U, p));
    surfaceScalarField phiHbyA("phiHbyA", voidfractionf*fvc::flux(HbyA));

    // u = HbyA - rAU w grad p with w = eps_f (A) or 1 (B), so the
    // superficial flux is eps_f HbyA_f - eps_f w rAU snGrad(p) |S_f|
    const surfaceScalarField Dp("Dp", voidfractionf*pressureWeightf*rAUf);

    while (piso.correctNonOrthogonal())
    {
        fvScalarMatrix pEqn
        (
            fvm::laplacian(Dp, p) == fvc::div(phiHbyA) + ddtVoidfraction
        );
        pEqn.setReference(pRefCell, pRefValue);
        pEqn.solve(mesh.solver(p.select(piso.finalInnerIter())));
        if (piso.finalNonOrthogonalIter())
        {
            phi = phiHbyA - pEqn.flux();
        }
    }

    pressureGradient(gradp);
    U = HbyA - rAU*pressureWeight*gradp;
    U.correctBoundaryConditions();
}
