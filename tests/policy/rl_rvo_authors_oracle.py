#!/usr/bin/env python3
"""Independent oracle for tests/policy (RlRvoAuthors.*): RL-RVO's authors' actor, written from their
network definition (rl_rvo_nav/policy/policy_rnn_ac.py: rnn_Reader.obs_rnn, GaussianActor, mlp) in
NumPy, on the raw tensors of THEIR archive (pre_train.pt), read here with Python's own pickle machine
and zipfile, not with SwarmNav's reader or importer. Prints the mean action of each fixed observation
(their layout: [v_x, v_y, v_des_x, v_des_y, theta, r, row_1 ... row_n], rows of 8).

    python3 tests/policy/rl_rvo_authors_oracle.py pre_train.pt

Standard library + NumPy only; no torch.
"""
import pickle
import sys
import zipfile

import numpy as np


class _Anything:
    """Stands in for every class the pickle names (their modules, torch's): keeps the state dict."""

    def __init__(self, *args, **kwargs):
        pass

    def __setstate__(self, state):
        self.__dict__.update(state if isinstance(state, dict) else {})


def load_state(path):
    z = zipfile.ZipFile(path)
    root = z.namelist()[0].split("/")[0]

    def rebuild_tensor(storage, offset, size, stride, *rest):
        data = storage
        return np.lib.stride_tricks.as_strided(data[offset:], shape=size,
                                               strides=[s * 4 for s in stride]).copy()

    class Unpickler(pickle.Unpickler):
        def find_class(self, module, name):
            if (module, name) == ("torch._utils", "_rebuild_tensor_v2"):
                return rebuild_tensor
            if (module, name) == ("torch._utils", "_rebuild_parameter"):
                return lambda t, *a: t
            if (module, name) == ("collections", "OrderedDict"):
                return dict
            if module in ("__builtin__", "builtins") and name == "set":
                return set
            return _Anything

        def persistent_load(self, pid):
            kind, _storage_type, key, _device, numel = pid
            assert kind == "storage"
            return np.frombuffer(z.read(f"{root}/data/{key}"), dtype="<f4", count=numel)

    return Unpickler(z.open(f"{root}/data.pkl")).load()


def params(module, prefix=""):
    out = {}
    for k, v in module.__dict__.get("_parameters", {}).items():
        if v is not None:
            out[prefix + k] = v
    for k, m in module.__dict__.get("_modules", {}).items():
        out.update(params(m, prefix + k + "."))
    return out


def gru_direction(x, w_ih, w_hh, b_ih, b_hh):
    """torch.nn.GRU, one direction over the rows of x (gates r, z, n)."""
    hid = w_hh.shape[1]
    h = np.zeros(hid, dtype=np.float64)
    sig = lambda a: 1.0 / (1.0 + np.exp(-a))
    for row in x:
        gi = w_ih @ row + b_ih
        gh = w_hh @ h + b_hh
        r = sig(gi[:hid] + gh[:hid])
        z = sig(gi[hid:2 * hid] + gh[hid:2 * hid])
        n = np.tanh(gi[2 * hid:] + r * gh[2 * hid:])
        h = (1 - z) * n + z * h
    return h


def actor_mean(p, obs, state_dim=6, input_dim=8):
    """rnn_Reader.obs_rnn, then GaussianActor.net_out (mlp: Linear-ReLU-Linear-ReLU-Linear-Tanh)."""
    g = "pi.rnn_reader.rnn_net."
    f = lambda k: p[g + k].astype(np.float64)
    robot_state = obs[:state_dim]
    moving = obs[state_dim:].reshape(-1, input_dim)
    h_f = gru_direction(moving, f("weight_ih_l0"), f("weight_hh_l0"), f("bias_ih_l0"), f("bias_hh_l0"))
    h_b = gru_direction(moving[::-1], f("weight_ih_l0_reverse"), f("weight_hh_l0_reverse"),
                        f("bias_ih_l0_reverse"), f("bias_hh_l0_reverse"))
    x = np.concatenate([robot_state, h_f + h_b])  # torch.cat((robot_state, torch.sum(hn, 0)))
    mu, var = x.mean(), x.var()
    x = (x - mu) / np.sqrt(var + 1e-5) * p["pi.rnn_reader.ln.weight"] + p["pi.rnn_reader.ln.bias"]
    L = lambda i, v: p[f"pi.net_out.{i}.weight"].astype(np.float64) @ v + p[f"pi.net_out.{i}.bias"]
    x = np.maximum(L(0, x), 0.0)
    x = np.maximum(L(2, x), 0.0)
    return np.tanh(L(4, x))


# The fixed observations of the C++ test, in their layout. Rows as rvo_inter.py builds them:
# [apex_x, apex_y, cos(left), sin(left), cos(right), sin(right), min_dis, 1/(exp_time + 0.2)].
OBSERVATIONS = [
    # nothing in range: one zero row (their ir_gym.observation)
    [0.0, 0.0, 1.5, 0.0, 0.0, 0.3] + [0.0] * 8,
    # one robot 2 m ahead, both at 1 m/s head-on (R_c 0.3 + 0.2: half-angle asin(0.25))
    [1.0, 0.0, 1.5, 0.0, 0.0, 0.3, 0.0, 0.0, 0.97, 0.25, 0.97, -0.25, 1.8, 1.25],
    # two rows, moving diagonally, the second the more dangerous
    [0.5, 0.5, 1.06, 1.06, 0.79, 0.3,
     0.2, 0.6, -0.31, 0.95, -0.8, 0.6, 2.5, 0.0,
     0.6, 0.1, 0.92, 0.39, 0.6, -0.8, 0.9, 2.0],
    # five rows (a full observation)
    [-0.3, 1.2, 0.0, 1.5, 1.82, 0.3,
     0.0, 0.0, 0.5, 0.87, -0.5, 0.87, 3.1, 0.0,
     0.1, -0.2, 0.71, 0.71, 0.97, -0.26, 2.2, 0.0,
     -0.4, 0.6, -0.99, 0.14, -0.6, 0.8, 1.4, 0.38,
     0.3, 0.3, 0.26, 0.97, 0.87, 0.5, 0.8, 1.02,
     -0.1, 0.9, 0.0, 1.0, 0.6, 0.8, 0.35, 2.86],
]


def main():
    root = load_state(sys.argv[1])
    p = params(root)
    for obs in OBSERVATIONS:
        a = actor_mean(p, np.asarray(obs, dtype=np.float64))
        print(f"{a[0]:.7f} {a[1]:.7f}")


if __name__ == "__main__":
    main()
