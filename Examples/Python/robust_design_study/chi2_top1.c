#include <float.h>
void top1(const double* s, int ns, const double* t, int nt, int d, long* out){
  for(int a=0;a<ns;++a){ const double* x=s+(long)a*d; double best=DBL_MAX; long bi=0;
    for(int b=0;b<nt;++b){ const double* y=t+(long)b*d; double acc=0;
      for(int k=0;k<d;++k){ double p=x[k]+y[k], q=x[k]-y[k]; acc += p>0 ? q*q/p : 0; }
      if(acc<best){best=acc;bi=b;} }
    out[a]=bi; } }
