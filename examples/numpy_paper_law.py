"""The paper's printed law written in numpy, as a polyform Python law: the template for your own.

    import polyform
    from numpy_paper_law import paper_law
    e = polyform.load("configs/printed_hexagon.json")
    sim = polyform.Simulation(e, model="point-mass", law=paper_law(e.to_dict()["law"]))

u_i = u_alpha + u_gamma (paper eqs. (12), (14)) with the law section's defaults: distances in
metres (d_alpha = ||d||_sigma), n_ij the sigma-norm gradient, binary a_ij, the pull to q_c; no
obstacle term and no barrier, so it is the C++ law only where those are off (no obstacles,
law.barrier_range 0). On point masses it gives the C++ law's trajectory to within 1e-13 m
(tests/python/test_python_law.py).
"""
import numpy as np


def paper_law(law: dict):
    """A law callable for the gains of `law` (an experiment's law section, as to_dict() gives it)."""
    eps, h = law["epsilon"], law["h_alpha"]

    def sigma_norm(x):
        return (np.sqrt(1.0 + eps * x * x) - 1.0) / eps  # paper (5), square restored

    d_alpha, r_alpha = sigma_norm(law["d"]), sigma_norm(law["r"])

    def rho_h(z):  # paper (7)
        fall = 0.5 * (1.0 + np.cos(np.pi * (z - h) / (1.0 - h)))
        return np.where(z < h, 1.0, np.where(z <= 1.0, fall, 0.0))

    def u(state):
        q, p = state.positions, state.velocities
        n = len(q)
        # Every (i, j) of the neighbour lists, i's row repeated once per neighbour.
        rows = np.repeat(np.arange(n), np.diff(state.neighbour_offset))
        cols = state.neighbour_index
        q_ij = q[cols] - q[rows]
        norm2 = (q_ij * q_ij).sum(axis=1)
        z = sigma_norm(np.sqrt(norm2))
        s = z - d_alpha
        phi = rho_h(z / r_alpha) * s / np.sqrt(1.0 + s * s)  # phi_alpha, paper (13)
        n_ij = q_ij / np.sqrt(1.0 + eps * norm2)[:, None]
        pair = law["k_f1"] * phi[:, None] * n_ij + law["k_f2"] * (p[cols] - p[rows])  # (12)
        u_alpha = np.stack([np.bincount(rows, pair[:, k], minlength=n) for k in range(2)], axis=1)
        u_gamma = -law["k_c1"] * (q - state.centre) - law["k_c2"] * (p - state.centre_velocity)  # (14)
        return u_alpha + u_gamma

    return u
