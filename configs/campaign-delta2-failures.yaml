# A failure sweep of the guided Delta II ascent (delta2-guided.yaml: UPFG from 116 s, load
# relief, Dawn to a 185 km parking orbit from SLC-17B) over every failure mode, at the
# dispersion levels of campaign-delta2-dispersions.yaml (in which 99.99 % of 10 000 nominal
# flights reach orbit): where do the vehicle, its dropped stages and its fragments come down,
# and with what probability per flight?
campaign:
  name: delta2-failures
  mission: delta2-guided.yaml
  runs: 2000
  seed: 20040615
  threads: 0                       # all cores
  # Looser than the single-trajectory config (rel 1e-9): 2.5x faster, the same orbit, dropped
  # stages within ~10 m after 2 500 km; tumbling re-entries are chaotic at any tolerance.
  integrator: {rel_tol: 1.0e-7, abs_tol: 1.0e-4}
  # The dropped stages and the fragments need their impact point to metres, not the vehicle's
  # millimetres, and they step over the models' kinks (wind and US76 knots) instead of restarting
  # there: against a rel 1e-11 reference restarted at every kink, over 300 runs
  # (tools/tolerance-study.sh, README), these settings miss by 1.6-1.8 m median, 4.6-10 m at the
  # 99th percentile, 15 m at worst, and fly those bodies on 8.3k RHS evaluations a run instead
  # of 15.9k with restarts at the kinks (whose errors are 0.7/2.4/3.5 m).
  element_integrator: {rel_tol: 1.0e-5, abs_tol: 1.0e-2, restart_at_kinks: false}
  fragment_integrator: {rel_tol: 1.0e-5, abs_tol: 1.0e-2, restart_at_kinks: false}
  # A suborbital coast (a flight short of orbit) takes longer than the ascent to land.
  max_time: 7200
  # Dispersions of every run (each drawn from the run's own streams; 1 sigma unless a range):
  # the levels a Delta II analyst would use, each with its source or rationale (as in
  # campaign-delta2-dispersions.yaml).
  dispersions:
    # Liquid engines: Isp 0.4 % (typical acceptance-test spread of an engine's vacuum Isp is
    # 0.3-0.5 %), thrust 1 % (below, thrust.*.scale).
    - {key: "vehicle.elements[first_stage].motor.isp", relative: {normal: [0, 0.004]}}
    - {key: "vehicle.elements[second_stage].motor.isp", relative: {normal: [0, 0.004]}}
    # Propellant loads: 0.3 % (loading accuracy of cryogenic and storable loads, 0.2-0.5 %).
    - {key: "vehicle.elements[first_stage].motor.propellant_mass", relative: {normal: [0, 0.003]}}
    - {key: "vehicle.elements[second_stage].motor.propellant_mass", relative: {normal: [0, 0.003]}}
    # Dry masses: 1.5 % of the stage structures (weighed hardware; the spread is what is not weighed).
    - {key: "vehicle.elements[first_stage].parts[0].shell.mass", relative: {normal: [0, 0.015]}}
    - {key: "vehicle.elements[second_stage].parts[0].shell.mass", relative: {normal: [0, 0.015]}}
    - {key: "vehicle.elements[payload].parts[0].lumped.mass", absolute: {uniform: [-20, 20]}}
    # Aerodynamics: axial force 5 % (Missile-Datcom-class predictions against wind-tunnel data).
    - {key: vehicle.drag_scale, value: {normal: [1, 0.05]}}
    # Density: 5 % (month-to-month variability of density at 10-60 km in the Range Reference
    # Atmosphere is 3-8 %), truncated at +-20 %.
    - {key: environment.atmosphere.density_scale, value: {truncated_normal: [1, 0.05, 0.8, 1.2]}}
    # Liftoff: heading 0.1 deg (platform alignment), a pitch-rate disturbance of 0.05 deg/s.
    - {key: launch.attitude_deg.yaw, absolute: {normal: [0, 0.1]}}
    - {key: launch.body_rate_dps.q, value: {normal: [0, 0.05]}}
    - {key: launch.window_offset, value: {uniform: [0, 1800]}}   # a 30-minute launch window
  thrust:
    # Liquid thrust 1 %; the RS-27A's slow drift as Gauss-Markov noise of 0.5 % over 10 s.
    - {motor: first_stage, scale: {normal: [1, 0.01]}, noise: {sigma: 0.005, correlation_time: 10, step: 5}}
    - {motor: second_stage, scale: {normal: [1, 0.01]}}
    # GEM-40 solids: the burn rate of a grain (its temperature, its propellant batch) scales the
    # thrust and shortens the burn together: scale and stretch, each 2 %, correlated -0.97
    # below, so the total impulse (fixed by the propellant mass) varies by only
    # 2 % sqrt(2 (1 - 0.97)) = 0.5 % (see correlations).
    - {motor: strap_on, scale: {normal: [1, 0.02]}, stretch: {normal: [1, 0.02]}}   # each strap_on_N
  correlations:
    # The four GEM-40s of one vehicle share a propellant lot and the day's temperature: their
    # burn-rate factors are correlated 0.99, so their burn times differ by only
    # 2 % sqrt(2 (1 - 0.99)) = 0.3 % (~0.2 s at burnout; the TVC holds that asymmetry).
    # Kronecker product of the pair's [[1, -0.97], [-0.97, 1]] and the motors' equicorrelation.
    - values: [thrust.strap_on_1.scale, thrust.strap_on_1.stretch, thrust.strap_on_2.scale, thrust.strap_on_2.stretch, thrust.strap_on_3.scale, thrust.strap_on_3.stretch, thrust.strap_on_4.scale, thrust.strap_on_4.stretch]
      matrix:
        - [1, -0.97, 0.99, -0.9603, 0.99, -0.9603, 0.99, -0.9603]
        - [-0.97, 1, -0.9603, 0.99, -0.9603, 0.99, -0.9603, 0.99]
        - [0.99, -0.9603, 1, -0.97, 0.99, -0.9603, 0.99, -0.9603]
        - [-0.9603, 0.99, -0.97, 1, -0.9603, 0.99, -0.9603, 0.99]
        - [0.99, -0.9603, 0.99, -0.9603, 1, -0.97, 0.99, -0.9603]
        - [-0.9603, 0.99, -0.9603, 0.99, -0.97, 1, -0.9603, 0.99]
        - [0.99, -0.9603, 0.99, -0.9603, 0.99, -0.9603, 1, -0.97]
        - [-0.9603, 0.99, -0.9603, 0.99, -0.9603, 0.99, -0.97, 1]
  # Winds: the mission's mean profile (westerly, 20 m/s at 12 km) scaled by 0-2.5 (sigma 0.5: a
  # day's jet stream from calm to 50 m/s), turned by 40 deg (1 sigma), plus altitude-correlated
  # gusts of 4 m/s per component over 2 km up to 25 km.
  wind:
    scale: {truncated_normal: [1, 0.5, 0, 2.5]}
    rotation_deg: {normal: [0, 40]}
    noise: {sigma: 4, correlation_length: 2000, step: 500, top: 25000}
  # Kept beside the tables: the nominal with its IIP trace, and the whole flight (attitude, rates,
  # mass, forces; every dropped element and fragment) of the first runs, re-flown from (seed, run).
  record:
    sample_interval: 1.0
    nominal: true
    histories: {first: 10}
  # The FTS command link along every run: the stations, antennas and command uplinks of
  # link-delta2.yaml (its figures illustrative), the best command link's margin sampled every
  # 0.5 s. In the loop, a destruct takes effect only if the vehicle receives the command
  # (margin >= closes_at_db above its receiver's threshold) when it is due; the range sends it
  # again every retry_step for retry_window seconds (ILLUSTRATIVE: the range's procedure), and a
  # vehicle that never receives it flies on unterminated.
  link:
    config: link-delta2.yaml
    sample_interval: 0.5
    in_the_loop: true
    closes_at_db: 0
    retry_window: 10
    retry_step: 0.5
  # The probability model (14 CFR 450.131(d)-(f)), separate from the sampling below. Pf from the
  # Delta II record by 14 CFR 417 App. C A417.25(b)(5): 2 failures in 155 flights -> the midpoint
  # of the two-sided 60 % binomial interval [0.00532, 0.0274] = 0.0164 per flight. Phases are the
  # significant flight periods (the analysis windows); a constant conditional failure rate over
  # them, doubled during the strap-on burn (ignition, max-q, the GEM-40 case that split on Delta
  # 241 in 1997). The mode shares per phase are an illustrative failure-mode allocation, not Delta
  # II data: replace them with the vehicle's failure-mode and effects analysis.
  probability:
    pf: {flights: 155, failures: 2, source: "Delta II 1989-2018: GPS IIR-1 1997 and Koreasat 1 1995 (a strap-on that did not separate)"}
    phases:
      - name: strap_on_burn
        start: 0
        end: 64
        rate_factor: 2
        modes: {engine_cutoff: 0.15, partial_thrust: 0.10, tvc_hardover: 0.15, stuck_nozzle: 0.10, tumble: 0.05,
                malfunction_turn: 0.10, breakup: 0.30, strap_on_stays: 0.05}
      - name: first_stage_early
        start: 64
        end: 116
        modes: {engine_cutoff: 0.25, partial_thrust: 0.15, tvc_hardover: 0.15, stuck_nozzle: 0.10, tumble: 0.05,
                malfunction_turn: 0.10, early_fairing: 0.05, breakup: 0.15}
      # From 116 s the guidance steers: its failures (a frozen command, a navigation bias) enter.
      - name: first_stage_late
        start: 116
        end: 263
        modes: {engine_cutoff: 0.25, partial_thrust: 0.20, tvc_hardover: 0.15, stuck_nozzle: 0.05, tumble: 0.05,
                malfunction_turn: 0.10, guidance_freeze: 0.05, navigation_error: 0.05, breakup: 0.10}
      - name: second_stage
        start: 263
        end: 691
        modes: {engine_cutoff: 0.40, partial_thrust: 0.25, tumble: 0.10, malfunction_turn: 0.10, guidance_freeze: 0.075,
                navigation_error: 0.075}
  # Sampling: failures are rare (1.6 %), so the failure strata get 40 times their share of the
  # runs; each run weighs P(s) / n_s of its stratum, so the estimates stay unbiased.
  sampling:
    allocation: proportional
    failure_factor: 40
    min_runs: 2
  failures:
    - {name: nominal, kind: none}
    - {name: engine_cutoff, kind: thrust_termination}
    - name: partial_thrust
      kind: partial_thrust_loss
      thrust_fraction: {uniform: [0.3, 0.9]}
    - {name: tvc_hardover, kind: tvc_hardover}
    - {name: stuck_nozzle, kind: stuck_nozzle}
    - name: tumble
      kind: tumble
      rate_dps: {uniform: [5, 30]}
    - name: malfunction_turn       # the command turns at a constant rate in a random plane
      kind: malfunction_turn
      rate_dps: {uniform: [1, 10]}
    - {name: guidance_freeze, kind: guidance_freeze}
    - name: navigation_error       # an IMU fault: the navigated state off by a bias
      kind: navigation_error
      position_bias_m: {uniform: [0, 2000]}
      velocity_bias_mps: {uniform: [0, 5]}
    - {name: strap_on_stays, kind: no_separation, element: strap_on_2}
    - {name: early_fairing, kind: premature_separation, element: fairing}
    - {name: breakup, kind: breakup}
  fragments:                       # breakup debris: shares of the vehicle mass at breakup
    - {name: tank_panels, count: 8, mass_fraction: 0.5, area: 6.0, drag_coefficient: 1.2, delta_v: {uniform: [5, 40]}}
    - {name: engine, count: 1, mass_fraction: 0.2, area: 2.0, drag_coefficient: 0.8, delta_v: {uniform: [0, 10]}}
    - {name: small_debris, count: 20, mass_fraction: 0.3, area: 0.5, drag_coefficient: 1.0, delta_v: {uniform: [10, 80]}}
