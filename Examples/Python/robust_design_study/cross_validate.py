"""Leave-one-class-out cross-validation over the grid's results: for each held-out class, the parameters that
maximise the mean fraction within 0.05 over the three pair kinds on the other three classes; prints held-out.
"""
import json, sys, numpy as np, collections
rows=[json.loads(l) for l in open(sys.argv[1] if len(sys.argv) > 1 else 'res_split_1.jsonl')]
tab=collections.defaultdict(dict)
for r in rows: tab[(r['tf'],r['sf'],r['nr'])][(r['cls'],r['kind'])]=np.array(r['e'])
combos=[c for c in tab if len(tab[c])==12]
classes=['wolf','centaur','cat','horse']; kinds=['shared','remeshed','cross']
score=lambda c,cls: np.mean([np.mean(tab[c][(x,k)]<=0.05) for x in cls for k in kinds])
print('combos',len(combos))
for c in sorted(combos): print(c, round(score(c,classes),3), {k: round(np.mean([np.mean(tab[c][(x,k)]<=0.05) for x in classes]),3) for k in kinds})
held={}
for h in classes:
    train=[x for x in classes if x!=h]; best=max(combos,key=lambda c: score(c,train))
    held[h]=best; print('held out',h,'chosen',best, {k: round(float(np.mean(tab[best][(h,k)]<=0.05)),3) for k in kinds})
for k in kinds: print(k,'held-out mean', round(np.mean([np.mean(tab[held[h]][(h,k)]<=0.05) for h in classes]),3))
