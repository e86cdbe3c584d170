"""Context bands against discs: the robust signature as in the product (16 signed levels, t = 5e-5 A), the context
as discs D_j or as bands j D_j − (j−1) D_{j−1}, over s ∈ {2e-3, 4e-3, 8e-3} A and nr ∈ {8, 10}; one JSON line per
(option set, class, pair kind) with the 300 errors, for cross_validate.py.

Usage: bands_grid.py [PART PARTS]   (run PART = 0..PARTS-1 in parallel, then cat res_bands_*.jsonl)
"""
from prototype import *
import json

T, LEVELS = 5e-5, 16


def normals(C, F):
    fn = np.cross(C[F[:, 1]] - C[F[:, 0]], C[F[:, 2]] - C[F[:, 0]])
    N = np.zeros_like(C)
    for c in range(3):
        np.add.at(N, F[:, c], fn)
    return N / np.maximum(np.linalg.norm(N, axis=1, keepdims=True), 1e-300)


def signature(m):
    C, S, lu = m['V'].copy(), [], solver(m, T)
    for _ in range(LEVELS):
        Cn = lu.solve(m['M'][:, None] * C)
        h = ((C - Cn) / np.sqrt(m['A']) * normals(Cn, m['F'])).sum(1)
        S += [np.maximum(h, 0), np.maximum(-h, 0)]
        C = Cn
    return np.stack(S, 1)


def context(m, S, s, nr, bands):
    lu, D, out = solver(m, s), S, [S]
    for j in range(1, nr + 1):
        Dn = np.maximum(lu.solve(m['M'][:, None] * D), 0)
        out.append(np.maximum(j * Dn - (j - 1) * D, 0) if bands and j > 1 else Dn)
        D = Dn
    return np.concatenate(out, 1)


if __name__ == '__main__':
    part, parts = (int(sys.argv[1]), int(sys.argv[2])) if len(sys.argv) > 2 else (0, 1)
    combos = [(b, s, nr) for b in (0, 1) for s in (2e-3, 4e-3, 8e-3) for nr in (8, 10)][part::parts]
    setups = {(cls, kind): pair_setup(kind, a, b) for cls, (a, b) in CLASSES.items() for kind in ('shared', 'remeshed', 'cross')}
    signatures = {}
    for bands, s, nr in combos:
        features, scores = {}, {}
        for (cls, kind), (A_, B_, src, dist) in setups.items():
            for name in (A_, B_):
                if name not in features:
                    m = mesh(name)
                    if name not in signatures:
                        signatures[name] = signature(m)
                    features[name] = context(m, signatures[name], s, nr, bands)
            e = errors(kind, B_, chi2_top1(None, features[A_], None, features[B_], src), dist)
            scores.setdefault(kind, []).append(float(np.mean(e <= 0.05)))
            with open(f'res_bands_{part}.jsonl', 'a') as f:
                f.write(json.dumps(dict(tf=bands, sf=s, nr=nr, cls=cls, kind=kind, e=e.tolist())) + '\n')
        print('bands' if bands else 'discs', s, nr, {k: round(np.mean(v), 3) for k, v in scores.items()}, flush=True)
