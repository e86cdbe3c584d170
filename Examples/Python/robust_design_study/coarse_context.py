"""An experiment, not in the product: the robust context's heat steps on a coarse space (Documentation/robustness.md,
"Speed"). Aggregates: the vertices of each voxel of side CELL x sqrt(area), split into connected pieces; P: their
indicators smoothed by about (side / mean edge)^2 / 2 one-ring averages, rows summing to 1; each step
D_j = max(0, P (P^T (M + sL) P)^{-1} P^T M D_{j-1}), bands as in the product. Prints the scores and, per mesh,
(vertices, aggregates, smoothing steps, relative L2 difference to the exact context).

Usage: coarse_context.py [CELL]   (default 0.02)
"""
from bands_grid import *
from scipy.sparse.csgraph import connected_components
CELL=float(sys.argv[1]) if len(sys.argv)>1 else 0.02
def prolongation(m):
    V,F,A=m['V'],m['F'],m['A']; n=len(V); h=CELL*np.sqrt(A)
    key=np.floor((V-V.min(0))/h).astype(np.int64); k=(key[:,0]*1000003+key[:,1])*1000003+key[:,2]
    _,cell=np.unique(k,return_inverse=True)
    i=np.concatenate([F[:,0],F[:,1],F[:,2]]); j=np.concatenate([F[:,1],F[:,2],F[:,0]])
    same=cell[i]==cell[j]
    G=sp.coo_matrix((np.ones(same.sum()),(i[same],j[same])),shape=(n,n))
    nc,agg=connected_components(G,directed=False)
    P=sp.coo_matrix((np.ones(n),(np.arange(n),agg)),shape=(n,nc)).tocsr()
    W=sp.coo_matrix((np.ones(len(i)),(i,j)),shape=(n,n)).tocsr(); W=W.maximum(W.T)+sp.eye(n)
    W=sp.diags(1/np.asarray(W.sum(1)).ravel())@W
    edge=np.mean(np.linalg.norm(V[F[:,1]]-V[F[:,0]],axis=1))
    steps=int(np.ceil((h/edge)**2/2))
    for _ in range(steps): P=W@P
    P=sp.diags(1/np.asarray(P.sum(1)).ravel())@P
    return P.tocsc(), steps
def coarse_context(m, S, s, nr):
    P,steps=prolongation(m); M=sp.diags(m['M'])
    Ac=(P.T@((M+s*m['A']*m['L'])@P)).tocsc(); Ac=Ac+sp.eye(Ac.shape[0])*1e-14*Ac.diagonal().max(); lu=splu(Ac.tocsc()); R=(P.T@M).tocsr()
    D, out = S, [S]
    for j in range(1, nr + 1):
        Dn = np.maximum(P@lu.solve(R@D), 0)
        out.append(np.maximum(j * Dn - (j - 1) * D, 0) if j > 1 else Dn)
        D = Dn
    return np.concatenate(out, 1), P.shape[1], steps
setups = {(cls, kind): pair_setup(kind, a, b) for cls, (a, b) in CLASSES.items() for kind in ('shared', 'remeshed', 'cross')}
feats={}; sc={}; info={}
for (cls, kind), (A_, B_, src, dist) in setups.items():
    for name in (A_, B_):
        if name not in feats:
            m = mesh(name); S=signature(m); X,nc,st=coarse_context(m, S, 4e-3, 10); feats[name]=X
            exact=context(m,S,4e-3,10,True); info[name]=(len(m['V']),nc,st,round(float(np.linalg.norm(X-exact)/np.linalg.norm(exact)),3))
    e = errors(kind, B_, chi2_top1(None, feats[A_], None, feats[B_], src), dist)
    sc.setdefault(kind, []).append(float(np.mean(e <= 0.05)))
print('cell',CELL, {k: round(np.mean(x), 3) for k, x in sc.items()}, flush=True)
print(info)
