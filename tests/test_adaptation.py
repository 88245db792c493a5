"""RLS with projection, eqs (24)-(32): bounds, convergence, identifiability, covariance."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from controller_fmu.adaptation import RLSEstimator, project, regression
from controller_fmu.parameters import ARCParameters, derive

P = derive(ARCParameters())
LOW, HIGH = np.array(P.vector("_min")), np.array(P.vector("_max"))
TRUE = np.array([215.0, 265.0, 80.0, 265.0, -5.0, 10.0, 10.0, 0.0, 5.0])


@settings(max_examples=300, deadline=None)
@given(fraction=arrays(float, 9, elements=st.floats(0, 1)),
       step=arrays(float, 9, elements=st.floats(-1e6, 1e6)))
def test_projection_keeps_theta_in_its_bounds(fraction, step):
    theta = LOW + fraction * (HIGH - LOW)
    new = project(theta, step, LOW, HIGH)
    assert np.all(new >= LOW) and np.all(new <= HIGH)
    # (32): at an active bound, a component pushing outwards does not move
    at_high = (theta >= HIGH) & (step > 0)
    at_low = (theta <= LOW) & (step < 0)
    assert np.array_equal(new[at_high | at_low], theta[at_high | at_low])


def estimator(**overrides) -> RLSEstimator:
    settings_ = dict(mu=0.0, kappa=0.1, lambda_M=1000.0) | overrides
    return RLSEstimator(P.vector("_hat0"), LOW, HIGH, P.vector("Gamma0"), **settings_)


def test_rls_recovers_theta_from_persistently_exciting_data():
    rng = np.random.default_rng(1)
    rls = estimator()
    for _ in range(20000):
        phi = rng.normal(size=(9, 4))
        rls.update(phi, phi.T @ TRUE, 0.01)
    np.testing.assert_allclose(rls.theta, TRUE, rtol=0, atol=1e-3 * np.abs(TRUE).max())


def test_rls_identifies_only_w_plus_sigma_w_when_their_columns_coincide():
    """In (27) the W and sigma_w columns are both -1 in the heave row, 0 elsewhere."""
    rng = np.random.default_rng(2)
    true = TRUE.copy()
    true[4], true[8] = -5.0, 8.0  # W + sigma_w = 3
    rls = estimator()
    lin = np.zeros(13)
    for _ in range(20000):
        lin_f = rng.normal(size=13)
        lin[:4] = lin_f[:4] + rng.normal(size=4)  # independent filtered accelerations
        phi, _ = regression(lin_f, lin, np.zeros(3), 0.2)
        np.testing.assert_array_equal(phi[4], phi[8])
        rls.update(phi, phi.T @ true, 0.01)
    W, s_w = rls.theta[4], rls.theta[8]
    W0, s_w0 = P.W_hat0, P.sigma_w_hat0  # -5 (the nominal W) and 0
    assert abs((W + s_w) - 3.0) < 1e-3
    # Gamma0 is equal for both, so the correction of the sum (3 - (W0 + s_w0) = 8) is split
    # equally between them (4 and 4), not all into sigma_w as the truth (-5, 8) would need:
    # only the sum is identifiable
    assert abs((W - W0) - (s_w - s_w0)) < 1e-4 and abs(s_w - true[8]) > 3.0
    others = [i for i in range(9) if i not in (4, 8)]
    np.testing.assert_allclose(rls.theta[others], true[others], atol=1e-3 * 265)


@settings(max_examples=50, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), mu=st.sampled_from([0.0, 0.05, 0.5]),
       scale=st.floats(0.01, 100.0))
def test_gamma_stays_symmetric_positive_definite_and_bounded(seed, mu, scale):
    rng = np.random.default_rng(seed)
    rls = estimator(mu=mu, kappa=0.1, lambda_M=200.0)
    for k in range(300):
        phi = scale * rng.normal(size=(9, 4)) * (k % 50 < 10)  # bursts of excitation
        rls.update(phi, rng.normal(size=4), 0.01)
        G = rls.Gamma
        assert np.array_equal(G, G.T)
        eigenvalues = np.linalg.eigvalsh(G)
        assert eigenvalues[0] > 0.0
        # frozen above lambda_M: it can overshoot by at most one step of forgetting
        assert eigenvalues[-1] <= 200.0 * (1.0 + 0.01 * mu) + 1e-9


def test_without_excitation_theta_does_not_move():
    rls = estimator()
    before = rls.theta.copy()
    rls.update(np.zeros((9, 4)), np.zeros(4), 0.01)
    np.testing.assert_array_equal(rls.theta, before)
