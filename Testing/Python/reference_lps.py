"""An independent, deliberately plain implementation of the 3DLPS definition (Documentation/definition.md), for cross-checking.

Dense matrices and an edge-keyed weight table: nothing is shared with Algorithms. Suitable for a few thousand
vertices.
"""
import numpy as np

DEGENERATE = 1e-12


def read_off(path):
    """Minimal OFF reader for well-formed triangle files (no colours)."""
    tokens = []
    with open(path) as f:
        for line in f:
            line = line.split("#")[0].strip()
            if line:
                tokens.extend(line.split())
    assert tokens[0].endswith("OFF")
    nv, nf = int(tokens[1]), int(tokens[2])
    pos = 4
    V = np.array(tokens[pos:pos + 3 * nv], dtype=float).reshape(nv, 3)
    pos += 3 * nv
    faces = []
    for _ in range(nf):
        k = int(tokens[pos])
        ids = [int(t) for t in tokens[pos + 1:pos + 1 + k]]
        pos += 1 + k
        for c in range(1, k - 1):  # fan
            faces.append((ids[0], ids[c], ids[c + 1]))
    return V, np.array(faces, dtype=int)


def unique_edges(F):
    edges = set()
    for a, b, c in F:
        for u, v in ((a, b), (b, c), (c, a)):
            if u != v:
                edges.add((min(u, v), max(u, v)))
    return sorted(edges)


def gaussian_operator(P, sigma):
    D2 = ((P[:, None, :] - P[None, :, :]) ** 2).sum(axis=2)
    W = np.where(np.sqrt(D2) < 3.0 * sigma, np.exp(-D2 / (2.0 * sigma * sigma)), 0.0)
    return W / W.sum(axis=1, keepdims=True)


def cotangent_weights(P, F):
    """Dense w_ij = sum over triangles containing edge ij of cot(opposite angle)."""
    n = len(P)
    W = np.zeros((n, n))
    for tri in F:
        p = P[tri]
        e = [p[(c + 2) % 3] - p[(c + 1) % 3] for c in range(3)]
        longest2 = max(float(np.dot(x, x)) for x in e)
        area2 = np.linalg.norm(np.cross(p[1] - p[0], p[2] - p[0]))
        if not area2 > DEGENERATE * longest2:
            continue
        for c in range(3):
            a = p[(c + 1) % 3] - p[c]
            b = p[(c + 2) % 3] - p[c]
            angle = np.arctan2(np.linalg.norm(np.cross(a, b)), np.dot(a, b))
            cot = np.cos(angle) / np.sin(angle)
            i, j = tri[(c + 1) % 3], tri[(c + 2) % 3]
            W[i, j] += cot
            W[j, i] += cot
    return W


def highpass(C, W, adjacency):
    sums = W.sum(axis=1)
    delta = np.zeros_like(C)
    for i in range(len(C)):
        if sums[i] > 0:
            delta[i] = C[i] - W[i] @ C / sums[i]
        elif adjacency[i].any():
            delta[i] = C[i] - C[adjacency[i]].mean(axis=0)
    return delta


def signature(V, F, levels=30, sigma_factor=1.0, sigma=0.0, gaussian="fixed", laplacian="updated",
              normalize="none"):
    n = len(V)
    edges = unique_edges(F)
    mean_edge = np.mean([np.linalg.norm(V[u] - V[v]) for u, v in edges])
    s = sigma if sigma > 0 else sigma_factor * mean_edge
    adjacency = np.zeros((n, n), dtype=bool)
    for u, v in edges:
        adjacency[u, v] = adjacency[v, u] = True
    scale = 1.0
    if normalize == "edge":
        scale = mean_edge
    elif normalize == "area":
        scale = np.sqrt(sum(0.5 * np.linalg.norm(np.cross(V[b] - V[a], V[c] - V[a])) for a, b, c in F))
    G = gaussian_operator(V, s)
    W_fixed = cotangent_weights(V, F) if laplacian == "fixed" else None
    C = V.copy()
    S = np.zeros((n, levels))
    for k in range(levels):
        if gaussian == "updated":
            G = gaussian_operator(C, s)
        C = G @ C
        W = W_fixed if W_fixed is not None else cotangent_weights(C, F)
        delta = highpass(C, W, adjacency)
        S[:, k] = np.linalg.norm(delta, axis=1) / scale
        C = C - delta
    return S, s
