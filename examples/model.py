"""The model at one state and along a loading path, from Python (import gtshearband)."""
import numpy as np

import gtshearband

m = gtshearband.Model(mu=0.4)  # the names of the CLI's --set; ValueError with the CLI's message
q = np.array([-1e-3, 2e-4, -1e-4, -5e-4, 0.1, -0.05])  # eps11 eps12 eps21 eps22 kappa1 kappa2
s, J = m.evaluate(q)  # s (6,), J (6, 6) with J[i, j] = ds_i/dq_j; ValueError for a bad state
print("s =", " ".join("%.17g" % v for v in s))
print("dsigma11/deps11 = %.17g" % J[0, 0])

path = np.outer(0.25 * np.arange(1, 5), q)  # 4 states along a loading path, shape (4, 6)
s_path = m.evaluate(path, tangent=False, threads=0)  # (4, 6); 0: all threads, GIL released
print("path sigma11:", " ".join("%.17g" % v for v in s_path[:, 0]))
