function octave_reference_table_a1(refdir, repetitions)
% The Table A1 system of models/cook2022-table-a1.yaml under the paper's
% reference MATLAB code (Didcock et al. 2022; GitHub
% posmlab/lamsa-template-model), for bench/octave-comparison.sh: CPU time
% (cputime) of solve_lamsa and of solve_direct_actuation in each of
% `repetitions` runs, then the last run's metrics (get_metrics), one line
% each:
%   reference REP LAMSA_CPU_S DIRECT_CPU_S
%   metrics lamsa t_to V v_to V direct t_to V v_to V
% Table A1 on the reference code's constructors (docs/octave-matlab.md maps
% them onto lamsa's components); its files are only read, never changed.
  addpath(fullfile(refdir, 'lib'));
  addpath(genpath(fullfile(refdir, 'components-library')));
  shims = fullfile(fileparts(mfilename('fullpath')), 'octave-shims');
  if exist(shims, 'dir')
    addpath(shims);
  end
  warning('off', 'all'); % its ode solvers' and loading's warnings, every run
  for rep = 1:repetitions
    lm = HillMuscleMotor(0.010, 20, 5, 200);      % L_opt (= L_initial), F_max, v_max, r_act
    um = LinearMotor(0.25, 1, 0.005);             % F_max, v_max, range
    ld = OneDMass(0.010, 0, 1);                   % m_end, m_rod, EMA
    lt = RoundedLatch(2e-4, 0.003, 0, 0);         % R, m_L, mu, v_0
    sp = ExponentialSpring(2000, 0.010, 2e-5, 20); % k_0, l_c, m_s, F_max
    t0 = cputime;
    [sol, tt] = solve_lamsa(lm, um, ld, lt, sp);
    t1 = cputime;
    [sol_da, tt_da] = solve_direct_actuation(lm, ld);
    t2 = cputime;
    printf('reference %d %.6f %.6f\n', rep, t1 - t0, t2 - t1);
  end
  m = get_metrics(sol, tt, ld, {'tto', 'vto'});
  m_da = get_metrics(sol_da, tt_da, ld, {'tto', 'vto'});
  printf('metrics lamsa t_to %.9g v_to %.9g direct t_to %.9g v_to %.9g\n', ...
         m('tto'), m('vto'), m_da('tto'), m_da('vto'));
end
