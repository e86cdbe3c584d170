"""An experiment: a mirror-sensitive part for the robust context. The robust signature, its context and WKS are
all unchanged by a reflection, so on a bilaterally symmetric shape a left point and its right twin look the same.
chi = n . (grad f x grad g) for two smooth fields f, g of the signature is intrinsic (pose-invariant) but changes
sign under a reflection (n . (a x b) is a pseudo-scalar). Its two parts max(chi, 0), max(-chi, 0), normalised to the
signature's mean and weighted by ALPHA, become two more signature columns before the context.

Usage: chirality_study.py FIELDS ALPHA [OUT.jsonl]   FIELDS: scales (D1 vs D3 of the summed signature) | parts
(D2 of the bulges vs D2 of the hollows) | levels (D1 of levels 13-16 vs D1 of levels 1-4); with OUT, one JSON line
per (class, pair kind) with the 300 errors, for cross_validate.py (tf = FIELDS, sf = ALPHA).
"""
import json
from bands_grid import *
FIELDS = sys.argv[1] if len(sys.argv) > 1 else 'scales'
ALPHA = float(sys.argv[2]) if len(sys.argv) > 2 else 1.0
S_CTX, NR = 4e-3, 10


def smooth(m, x, steps):
    lu = solver(m, S_CTX)
    for _ in range(steps):
        x = lu.solve(m['M'] * x)
    return x


def chirality(m, f, g):
    V, F = m['V'], m['F']
    N = np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]]); twice = np.linalg.norm(N, axis=1)
    ok = twice > 1e-14 * twice.max(); n = N / np.maximum(twice, 1e-300)[:, None]
    def grad(u):
        gsum = np.zeros_like(n)
        for c in range(3):
            e = V[F[:, (c + 2) % 3]] - V[F[:, (c + 1) % 3]]  # edge opposite corner c
            gsum += u[F[:, c]][:, None] * np.cross(n, e)
        return gsum / np.maximum(twice, 1e-300)[:, None]
    chi_t = np.where(ok, np.einsum('ij,ij->i', n, np.cross(grad(f), grad(g))), 0.0) * twice / 2
    area = np.where(ok, twice / 2, 0.0)
    num = np.zeros(len(V)); den = np.zeros(len(V))
    for c in range(3):
        np.add.at(num, F[:, c], chi_t); np.add.at(den, F[:, c], area)
    return num / np.maximum(den, 1e-300)


def fields(m, S):
    if FIELDS == 'scales':
        tot = S.sum(1); return smooth(m, tot, 1), smooth(m, tot, 3)
    if FIELDS == 'parts':
        return smooth(m, S[:, 0::2].sum(1), 2), smooth(m, S[:, 1::2].sum(1), 2)
    return smooth(m, S[:, 24:].sum(1), 1), smooth(m, S[:, :8].sum(1), 1)


def features(m):
    S = signature(m)
    chi = chirality(m, *fields(m, S))
    scale = S.mean() / max(np.abs(chi).mean(), 1e-300)
    extra = ALPHA * scale * np.stack([np.maximum(chi, 0), np.maximum(-chi, 0)], 1)
    return context(m, np.concatenate([S, extra], 1), S_CTX, NR, True)


if __name__ == '__main__':
    setups = {(cls, kind): pair_setup(kind, a, b) for cls, (a, b) in CLASSES.items() for kind in ('shared', 'remeshed', 'cross')}
    feats, sc, per = {}, {}, {}
    for (cls, kind), (A_, B_, src, dist) in setups.items():
        for name in (A_, B_):
            if name not in feats:
                feats[name] = features(mesh(name))
        e = errors(kind, B_, chi2_top1(None, feats[A_], None, feats[B_], src), dist)
        sc.setdefault(kind, []).append(float(np.mean(e <= 0.05))); per[(cls, kind)] = round(float(np.mean(e <= 0.05)), 3)
        if len(sys.argv) > 3:
            with open(sys.argv[3], 'a') as out:
                out.write(json.dumps(dict(tf=FIELDS, sf=ALPHA, nr=NR, cls=cls, kind=kind, e=e.tolist())) + '\n')
    print(FIELDS, ALPHA, {k: round(np.mean(x), 3) for k, x in sc.items()}, per, flush=True)
