"""Vectorised assembly of the u-u and u-p blocks of the finite-strain mixed tangent.

scikit-fem's ``BilinearForm`` calls its kernel once per pair of local basis functions (324 pairs for the
9-node vector Q2 element), each over all elements; at the default mesh that is most of a Newton
iteration's assembly. Here every element matrix comes from one ``einsum`` over the stacked basis
gradients, and the global (row, column) pattern is computed once per mesh. The tests hold both blocks to
scikit-fem's own assembly of the same forms.
"""

import numpy as np
from scipy.sparse import coo_matrix


class MixedTangent:
    """Assembler of K_uu = ∫ A : ∇δu ⊗ ∇v dX and K_up = ∫ (G : ∇v) δp dX on fixed bases.

    Parameters
    ----------
    displacement_basis : skfem.CellBasis
        Vector basis of u (its quadrature is shared by ``pressure_basis``).
    pressure_basis : skfem.CellBasis
        Scalar basis of p.
    """

    def __init__(self, displacement_basis, pressure_basis):
        ub, pb = displacement_basis, pressure_basis
        #: (local u functions, 2, 2, elements, points): ∂φ_i/∂X_J of each local function
        self._gradients = np.stack([np.asarray(phi[0].grad) for phi in ub.basis])
        #: (local p functions, elements, points)
        self._pressure_values = np.stack([np.asarray(phi[0]) for phi in pb.basis])
        self._dx = np.asarray(ub.dx)
        self._shape_uu, self._shape_up = (ub.N, ub.N), (ub.N, pb.N)
        u_dofs, p_dofs = ub.element_dofs, pb.element_dofs  # (local, elements)
        nu, npr, elements = u_dofs.shape[0], p_dofs.shape[0], u_dofs.shape[1]
        # element matrices are indexed (element, test, trial): rows are the test DOFs
        self._rows_uu = np.broadcast_to(u_dofs.T[:, :, None], (elements, nu, nu)).ravel()
        self._cols_uu = np.broadcast_to(u_dofs.T[:, None, :], (elements, nu, nu)).ravel()
        self._rows_up = np.broadcast_to(u_dofs.T[:, :, None], (elements, nu, npr)).ravel()
        self._cols_up = np.broadcast_to(p_dofs.T[:, None, :], (elements, nu, npr)).ravel()

    def displacement_block(self, A):
        """K_uu [N/m² per m of thickness] of the tangent ``A`` (2, 2, 2, 2, elements, points) [Pa], CSR."""
        weighted = np.einsum("ijkleq,akleq,eq->aijeq", A, self._gradients, self._dx, optimize=True)
        local = np.einsum("bijeq,aijeq->eba", self._gradients, weighted, optimize=True)
        return coo_matrix((local.ravel(), (self._rows_uu, self._cols_uu)), shape=self._shape_uu).tocsr()

    def coupling_block(self, G):
        """K_up [m per m of thickness] of the coupling ``G`` = ∂P/∂p (2, 2, elements, points) [-], CSR."""
        divergence = np.einsum("ijeq,bijeq,eq->beq", G, self._gradients, self._dx, optimize=True)
        local = np.einsum("beq,aeq->eba", divergence, self._pressure_values, optimize=True)
        return coo_matrix((local.ravel(), (self._rows_up, self._cols_up)), shape=self._shape_up).tocsr()
