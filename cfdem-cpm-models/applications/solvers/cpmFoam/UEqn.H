// cpmFoam: gas momentum, volume averaged (docs/model.md section 2), semi-implicit drag.
// Model A: -eps_f grad p and div(eps_f tau); Model B: -grad p and div(tau).
const volScalarField& viscousWeight = pressureWeight;

fvVectorMatrix UEqn
(
    fvm::ddt(voidfraction, U) - fvm::Sp(ddtVoidfraction, U)
  + fvm::div(phi, U) - fvm::Sp(fvc::div(phi), U)
  - fvm::laplacian(viscousWeight*nu, U)
  - fvc::div(viscousWeight*nu*dev2(T(fvc::grad(U))))
 ==
  - fvm::Sp(Ksl, U) + KslUs      // F_drag/rho_f = K_c (U_s - u_f)/rho_f
);

UEqn.relax();

if (piso.momentumPredictor())
{
    solve(UEqn == -pressureWeight*gradp);
}
