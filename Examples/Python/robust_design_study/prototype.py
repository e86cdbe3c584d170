"""The NumPy/SciPy prototype that chose the robust mode's design (Documentation/robustness.md).

Shared helpers: OFF reading, cotangent stiffness and lumped mass, the implicit heat ladder, the heat-average
context, the TOSCA pair protocol of evaluate_correspondence.py (300 sources, seed 0, geodesic error / sqrt(area)),
and a top-1 chi-square search in C (chi2_top1.c, compiled on first use with gcc -O3).
"""
import numpy as np, sys, time, itertools, os, pickle
import scipy.sparse as sp
from scipy.sparse.linalg import splu
from scipy.sparse.csgraph import dijkstra
HERE = os.path.dirname(os.path.abspath(__file__))
D = os.environ.get('LPS_DATA', os.path.join(HERE, '..', '..', '..', '..', 'shared', 'data'))
def read_off(p):
    with open(p) as f:
        toks = f.read().split()
    assert toks[0] == 'OFF'; n, f_, _ = map(int, toks[1:4])
    V = np.array(toks[4:4+3*n], float).reshape(n, 3)
    F = np.array(toks[4+3*n:4+3*n+4*f_], int).reshape(f_, 4)[:, 1:]
    return V, F
def laplace(V, F):
    n = len(V); L = sp.csr_matrix((n, n)); I=[];J=[];W=[]
    area = 0.5*np.linalg.norm(np.cross(V[F[:,1]]-V[F[:,0]], V[F[:,2]]-V[F[:,0]]), axis=1)
    for c in range(3):
        i, j, k = F[:, c], F[:, (c+1)%3], F[:, (c+2)%3]
        u, v = V[i]-V[k], V[j]-V[k]
        cot = (u*v).sum(1)/np.maximum(np.linalg.norm(np.cross(u, v), axis=1), 1e-300)
        I += [i, j, i, j]; J += [j, i, i, j]; W += [-0.5*cot, -0.5*cot, 0.5*cot, 0.5*cot]
    L = sp.coo_matrix((np.concatenate(W), (np.concatenate(I), np.concatenate(J))), shape=(n, n)).tocsc()
    M = np.bincount(F.ravel(), np.repeat(area/3, 3), minlength=n)
    return L, M, area.sum()
def graph(V, F):
    i = np.concatenate([F[:,0],F[:,1],F[:,2]]); j = np.concatenate([F[:,1],F[:,2],F[:,0]])
    n=len(V); g = sp.coo_matrix((np.linalg.norm(V[i]-V[j],axis=1),(i,j)),shape=(n,n)).tocsr()
    return g.maximum(g.T)
cache = {}
def mesh(name):
    if name not in cache:
        d = f'{D}/tosca_remeshed' if '_r' in name else f'{D}/tosca'
        V, F = read_off(f'{d}/{name}.off'); L, M, A = laplace(V, F)
        par = np.loadtxt(f'{d}/{name}.parents', dtype=int).reshape(-1,2) if '_r' in name else None
        cache[name] = dict(V=V, F=F, L=L, M=M, A=A, par=par, fac={})
    return cache[name]
def solver(m, frac):
    if frac not in m['fac']:
        m['fac'][frac] = splu((sp.diags(m['M']) + frac*m['A']*m['L']).tocsc())
    return m['fac'][frac]
def robust_lps(m, frac, levels):
    lu = solver(m, frac); C = m['V'].copy(); S = []
    for k in range(levels):
        Cn = lu.solve(m['M'][:, None]*C); S.append(np.linalg.norm(C-Cn, axis=1)); C = Cn
    return np.stack(S, 1)/np.sqrt(m['A'])
def robust_context(m, S, frac, nr):
    lu = solver(m, frac); X = S; out = [S]
    for j in range(nr):
        X = lu.solve(m['M'][:, None]*X); out.append(np.maximum(X, 0))
    return np.concatenate(out, 1)
CLASSES = {'wolf': ('wolf0','wolf1'), 'centaur': ('centaur0','centaur1'), 'cat': ('cat0','cat1'), 'horse': ('horse0','horse5')}
def pair_setup(kind, a, b):
    """sources (vertex ids on A mesh), truth on original B, target mesh name, distance rows"""
    rng = np.random.default_rng(0)
    if kind == 'shared':
        A_, B_ = a, b; src = rng.choice(len(mesh(a)['V']), 300, replace=False); truth = src
    else:
        A_ = a+'_r'; B_ = b+('_r' if kind=='remeshed' else '_r2')
        pa = mesh(A_)['par']; orig = np.flatnonzero(pa[:,0]==pa[:,1])
        src = rng.choice(orig, min(300, len(orig)), replace=False); truth = pa[src,0]
    mb = mesh(b); dist = dijkstra(graph(mb['V'], mb['F']), directed=False, indices=truth)/np.sqrt(mb['A'])
    return A_, B_, src, dist
def errors(kind, B_, pred, dist):
    rows = np.arange(len(pred))
    if kind == 'shared': return dist[rows, pred]
    pb = mesh(B_)['par']; return (dist[rows, pb[pred,0]] + dist[rows, pb[pred,1]])/2
import ctypes
import subprocess
_so = os.path.join(os.environ.get('TMPDIR', '/tmp'), 'lps_chi2_top1.so')
if not os.path.exists(_so):
    subprocess.check_call(['gcc', '-O3', '-march=native', '-shared', '-fPIC', os.path.join(HERE, 'chi2_top1.c'), '-o', _so])
_lib = ctypes.CDLL(_so)
def chi2_top1(srcmesh, Xs, tgtmesh, Xt, sources):
    s = np.ascontiguousarray(Xs[sources], float); t = np.ascontiguousarray(Xt, float); out = np.zeros(len(s), np.int64)
    P = ctypes.POINTER(ctypes.c_double)
    _lib.top1(s.ctypes.data_as(P), len(s), t.ctypes.data_as(P), len(t), s.shape[1], out.ctypes.data_as(ctypes.POINTER(ctypes.c_long)))
    return out
