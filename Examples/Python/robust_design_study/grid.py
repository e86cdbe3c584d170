# variants: signature = split signed mean-curvature (pos/neg channels) and/or geometric ladder via rungs
"""Grid over the robust parameters; one JSON line per (parameters, class, pair kind) with the 300 errors.

Usage: grid.py mag|split TIMES LEVELS RUNGS CONTEXT_TIMES SCALES, e.g. grid.py split 5e-5,1e-4 16 1 1e-3,2e-3 4,8
"""
from prototype import *
import json
variant = sys.argv[1]  # 'mag' or 'split'
TF = [float(x) for x in sys.argv[2].split(',')]; MM=int(sys.argv[3]); rungs=int(sys.argv[4])
SF = [float(x) for x in sys.argv[5].split(',')]; NR=[int(x) for x in sys.argv[6].split(',')]
setups = {(cls,kind): pair_setup(kind, a, b) for cls,(a,b) in CLASSES.items() for kind in ('shared','remeshed','cross')}
def normals(C, F):
    fn = np.cross(C[F[:,1]]-C[F[:,0]], C[F[:,2]]-C[F[:,0]]); N = np.zeros_like(C)
    for c in range(3): np.add.at(N, F[:,c], fn)
    return N/np.maximum(np.linalg.norm(N,axis=1,keepdims=True),1e-300)
def sig(m, tf):
    C = m['V'].copy(); S=[]
    per = MM//rungs
    for r in range(rungs):
        lu = solver(m, tf*(4**r))
        for k in range(per):
            Cn = lu.solve(m['M'][:,None]*C); d = (C-Cn)/np.sqrt(m['A'])
            if variant=='split':
                h = (d*normals(Cn,m['F'])).sum(1); S += [np.maximum(h,0), np.maximum(-h,0)]
            else: S.append(np.linalg.norm(d,axis=1))
            C = Cn
    return np.stack(S,1)
feat={}
for tf in TF:
  for sf in SF:
    for nr in NR:
        t0=time.time(); s={}
        for (cls,kind),(A_,B_,src,dist) in setups.items():
            X = {}
            for nm in (A_,B_):
                key=(nm,tf,sf)
                if key not in feat: m=mesh(nm); feat[key]=robust_context(m, sig(m,tf), sf, max(NR))
                w = feat[key].shape[1]//(max(NR)+1); X[nm]=feat[key][:, :(nr+1)*w]
            e = errors(kind, B_, chi2_top1(None, X[A_], None, X[B_], src), dist)
            s.setdefault(kind,[]).append(np.mean(e<=0.05))
            with open(f'res_{variant}_{rungs}.jsonl','a') as f: f.write(json.dumps(dict(tf=tf,sf=sf,nr=nr,m=MM,cls=cls,kind=kind,e=e.tolist()))+'\n')
        print(variant, rungs, tf, sf, MM, nr, {k:round(np.mean(v),3) for k,v in s.items()}, round(time.time()-t0,1), flush=True)
    feat.clear()
