"""The robust context's heat steps on a coarse space with a geometric partition of unity, the study behind
Algorithms/CoarseHeatSpace.h (Documentation/robustness.md, "Speed").

Aggregates, two ways:
  voxel     the vertices of each voxel of side CELL x sqrt(area), split into connected pieces;
  geodesic  (the product's) seeds in vertex order, each farther than CELL / 2 x sqrt(area) along edges from every
            earlier seed, and each vertex in the aggregate of its nearest seed along edges.
P(i, a) = phi(|x_i - c_a| / (RADIUS x CELL x sqrt(area))) over the vertex's own aggregate and those adjacent to it
(phi(r) = (1 - r^2)^2 for r < 1), rows summing to 1; coarse mass Mc = P^T M P and stiffness Lc = P^T L P
(Galerkin); the steps stay in coarse coordinates, y_1 = (Mc + s Lc)^-1 P^T M S, y_j = (Mc + s Lc)^-1 Mc y_{j-1},
and only the outputs D_j = max(0, P y_j) and the bands come back to the vertices. Prints the scores and, per mesh,
(vertices, aggregates, nonzeros per row of P, relative L2 difference to the exact context).

Usage: geometric_coarse_context.py voxel|geodesic [CELL [RADIUS]]   (defaults 0.02 1.5 for voxel; the product's
       geodesic setting is 0.03 0.75: seeds 0.015 sqrt(area) apart, weights reaching 1.5 seed spacings)
"""
from bands_grid import *
from scipy.sparse.csgraph import connected_components
MODE = sys.argv[1] if len(sys.argv) > 1 else 'geodesic'
CELL = float(sys.argv[2]) if len(sys.argv) > 2 else (0.03 if MODE == 'geodesic' else 0.02)
RADIUS = float(sys.argv[3]) if len(sys.argv) > 3 else (0.75 if MODE == 'geodesic' else 1.5)


def voxel_aggregates(V, F, h):
    n = len(V)
    key = np.floor((V - V.min(0)) / h).astype(np.int64); k = (key[:, 0] * 1000003 + key[:, 1]) * 1000003 + key[:, 2]
    _, cell = np.unique(k, return_inverse=True)
    i = np.concatenate([F[:, 0], F[:, 1], F[:, 2]]); j = np.concatenate([F[:, 1], F[:, 2], F[:, 0]])
    same = cell[i] == cell[j]
    G = sp.coo_matrix((np.ones(same.sum()), (i[same], j[same])), shape=(n, n))
    return connected_components(G, directed=False)


def geodesic_aggregates(V, F, h):
    n = len(V); G = graph(V, F).tocsr()
    dist = np.full(n, np.inf); seeds = []
    for v in range(n):
        if dist[v] > 0.5 * h:
            seeds.append(v)
            np.minimum(dist, dijkstra(G, indices=v, limit=h), out=dist)
    _, _, owner = dijkstra(G, indices=seeds, min_only=True, return_predecessors=True)
    lookup = {s: a for a, s in enumerate(seeds)}
    return len(seeds), np.array([lookup[o] for o in owner])


def prolongation(m):
    V, F, A = m['V'], m['F'], m['A']; n = len(V); h = CELL * np.sqrt(A)
    nc, agg = (geodesic_aggregates if MODE == 'geodesic' else voxel_aggregates)(V, F, h)
    i = np.concatenate([F[:, 0], F[:, 1], F[:, 2]]); j = np.concatenate([F[:, 1], F[:, 2], F[:, 0]])
    w = m['M']
    cent = np.stack([np.bincount(agg, w * V[:, d], nc) for d in range(3)], 1) / np.bincount(agg, w, nc)[:, None]
    adj = sp.coo_matrix((np.ones(len(i)), (agg[i], agg[j])), shape=(nc, nc)).tocsr()
    adj = ((adj + adj.T + sp.eye(nc)) > 0).tocsr()
    # candidates of vertex v: the aggregates adjacent to its own
    C = sp.coo_matrix((np.ones(n), (np.arange(n), agg)), shape=(n, nc)).tocsr() @ adj
    C = C.tocoo(); r = np.linalg.norm(V[C.row] - cent[C.col], axis=1) / (RADIUS * h)
    phi = np.where(r < 1, (1 - r * r) ** 2, 0.0)
    own = C.col == agg[C.row]; phi = np.where(own, np.maximum(phi, 1e-6), phi)
    P = sp.coo_matrix((phi, (C.row, C.col)), shape=(n, nc)).tocsr(); P.eliminate_zeros()
    P = sp.diags(1 / np.asarray(P.sum(1)).ravel()) @ P
    return P.tocsc()


def coarse_context(m, S, s, nr):
    P = prolongation(m); M = sp.diags(m['M'])
    Mc = (P.T @ M @ P).tocsc(); Lc = (P.T @ (m['L'] @ P)).tocsc()
    step = splu((Mc + s * m['A'] * Lc).tocsc())
    y = P.T @ (m['M'][:, None] * S); D, out = S, [S]
    for j in range(1, nr + 1):
        y = step.solve(y if j == 1 else Mc @ y); Dn = np.maximum(P @ y, 0)
        out.append(np.maximum(j * Dn - (j - 1) * D, 0) if j > 1 else Dn)
        D = Dn
    return np.concatenate(out, 1), P.shape[1], P.nnz / P.shape[0]


if __name__ == '__main__':
    setups = {(cls, kind): pair_setup(kind, a, b) for cls, (a, b) in CLASSES.items() for kind in ('shared', 'remeshed', 'cross')}
    feats = {}; sc = {}; info = {}
    for (cls, kind), (A_, B_, src, dist) in setups.items():
        for name in (A_, B_):
            if name not in feats:
                m = mesh(name); S = signature(m); X, nc, nnz = coarse_context(m, S, 4e-3, 10); feats[name] = X
                exact = context(m, S, 4e-3, 10, True)
                info[name] = (len(m['V']), nc, round(nnz, 1), round(float(np.linalg.norm(X - exact) / np.linalg.norm(exact)), 3))
        e = errors(kind, B_, chi2_top1(None, feats[A_], None, feats[B_], src), dist)
        sc.setdefault(kind, []).append(float(np.mean(e <= 0.05)))
    print(MODE, 'cell', CELL, 'radius', RADIUS, {k: round(np.mean(x), 3) for k, x in sc.items()}, flush=True)
    print(info)
