% test_lamsa.m — the MEX functions lamsa_run and lamsa_sweep under
% octave-cli (tests/octave/meson.build gives the environment): Table A1's
% metrics against tests/reference/table-a1.csv, equal to `lamsa run --json`
% for the same model, the time series ending at take-off, the Fig. 3 sweep
% against tests/reference/fig3.csv and equal to `lamsa sweep`'s CSV, as is
% a sweep with a coupled parameter and a point out of range, a bad model
% raising lamsa:model at its FILE:LINE:COL, ∞ in and out, bad arguments.  Any failed check is an error: octave-cli exits non-zero.
1;

function check(ok, varargin)
  if ~ok
    error('test_lamsa:failed', varargin{:});
  end
end

function check_close(got, want, what)
  check(abs(got - want) <= 1e-6 * abs(want), '%s: %.17g, expected %.17g', what, got, want);
end

% A CSV of numbers and words, as a struct of column cells (header names as
% they are) and the header itself.
function [rows, header] = read_csv(file)
  f = fopen(file, 'r');
  check(f >= 0, 'cannot open %s', file);
  header = strsplit(strtrim(fgetl(f)), ',');
  rows = {};
  line = fgetl(f);
  while ischar(line)
    if ~isempty(strtrim(line))
      rows{end + 1} = strsplit(strtrim(line), ',', 'CollapseDelimiters', false); %#ok<AGROW>
    end
    line = fgetl(f);
  end
  fclose(f);
end

function k = column_of(header, name)
  k = find(strcmp(header, name));
  check(numel(k) == 1, 'no column %s', name);
end

% The "NAME": NUMBER pairs of a piece of JSON text, as a struct, each
% number read by str2double (correctly rounded: jsondecode is not, in
% the last bits), the strings "inf"/"-inf" as ±Inf, null as NaN.
function values = json_numbers(text)
  values = struct();
  pairs = regexp(text, '"(\w+)": (null|"-?inf"|-?[0-9.]+(?:[eE][-+]?[0-9]+)?)', 'tokens');
  for k = 1:numel(pairs)
    values.(pairs{k}{1}) = str2double(strrep(pairs{k}{2}, '"', '')); % null: NaN
  end
end

% The text of the JSON object that follows "NAME": in text.
function object = json_object(text, name)
  start = strfind(text, ['"' name '": {']);
  check(~isempty(start), 'no "%s" in the JSON', name);
  depth = 0;
  for k = start(1) + numel(name) + 4:numel(text)
    depth = depth + (text(k) == '{') - (text(k) == '}');
    if depth == 0, break; end
  end
  object = text(start(1) + numel(name) + 4:k);
end

function s = json_string(text, name)
  s = regexp(text, ['"' name '": "([^"]*)"'], 'tokens', 'once');
  check(~isempty(s), 'no string "%s" in the JSON', name);
  s = s{1};
end

% s is, field by field and bit for bit, the CSV `lamsa sweep MODEL` writes:
% its header's names without the unit, words as cellstr, numbers (an empty
% cell NaN).
function same_as_cli(s, model, lamsa_exe)
  csv_file = [tempname() '.csv'];
  [rc, text] = system(sprintf('"%s" sweep "%s" -o "%s" --quiet 2>&1', lamsa_exe, model, csv_file));
  check(rc == 0, 'lamsa sweep failed: %s', text);
  [cli, cli_header] = read_csv(csv_file);
  delete(csv_file);
  delete([csv_file '.provenance.json']);
  fields = fieldnames(s);
  check(numel(fields) == numel(cli_header), '%d fields, %d CSV columns', numel(fields), ...
        numel(cli_header));
  for k = 1:numel(cli_header)
    name = regexprep(regexprep(cli_header{k}, ' \[.*\]$', ''), '[^A-Za-z0-9_]', '_');
    check(strcmp(fields{k}, name), 'field %d is %s, CSV column %s', k, fields{k}, cli_header{k});
    for i = 1:numel(cli)
      written = cli{i}{k};
      if iscell(s.(name))
        check(strcmp(s.(name){i}, written), '%s(%d): %s, CSV %s', name, i, s.(name){i}, written);
      else
        check(isequaln(s.(name)(i), str2double(written)), '%s(%d): %.17g, CSV %s', name, i, ...
              s.(name)(i), written);
      end
    end
  end
end

root = getenv('LAMSA_SOURCE_ROOT');
lamsa_exe = getenv('LAMSA_EXE');
addpath(getenv('LAMSA_MEX_DIR'));
table_a1 = fullfile(root, 'models', 'cook2022-table-a1.yaml');
fig3 = fullfile(root, 'models', 'cook2022-fig3.yaml');

%% Table A1 against the reference, every row (one load mass, one motor).
[rows, header] = read_csv(fullfile(root, 'tests', 'reference', 'table-a1.csv'));
check(numel(rows) >= 15, 'table-a1.csv has %d rows', numel(rows));
for i = 1:numel(rows)
  row = rows{i};
  value = @(name) str2double(row{column_of(header, name)});
  r = lamsa_run(table_a1, 'load.mass', value('load_mass'), ...
                'loading_motor.v_max', value('v_max'), 'loading_motor.r_act', value('r_act'));
  check(strcmp(r.status, 'ok') && strcmp(r.direct.status, 'ok'), 'row %d: %s/%s', i, ...
        r.status, r.direct.status);
  for k = 1:numel(header)
    parts = regexp(header{k}, '^(lamsa|direct)_(.*)$', 'tokens', 'once');
    if isempty(parts), continue; end
    if strcmp(parts{1}, 'lamsa'), metrics = r.metrics; else, metrics = r.direct.metrics; end
    check(isfield(metrics, parts{2}), 'row %d: no metric %s', i, header{k});
    check_close(metrics.(parts{2}), value(header{k}), sprintf('row %d %s', i, header{k}));
  end
  % The recorded series end at take-off, each system's.
  check(r.series.t(end) == r.metrics.t_to, 'row %d: LaMSA series ends at %.17g', i, r.series.t(end));
  check(r.direct.series.t(end) == r.direct.metrics.t_to, 'row %d: direct series end', i);
end

%% The same numbers as the command's JSON, ∞ (v_max) given and read back.
[rc, text] = system(sprintf('"%s" run "%s" --json --set load.mass=0.02 --set loading_motor.v_max=.inf', ...
                            lamsa_exe, table_a1));
check(rc == 0, 'lamsa run --json failed: %s', text);
r = lamsa_run(table_a1, 'load.mass', 0.02, 'loading_motor.v_max', Inf);
mine = {r, r.direct};
for s = 1:2
  theirs = json_object(text, {'lamsa', 'direct'}{s});
  check(strcmp(mine{s}.status, json_string(theirs, 'status')), 'status %s', mine{s}.status);
  metrics = json_numbers(json_object(theirs, 'metrics'));
  names = fieldnames(metrics);
  check(isequal(sort(fieldnames(mine{s}.metrics)), sort(names)), 'metric names differ from JSON');
  for k = 1:numel(names)
    check(mine{s}.metrics.(names{k}) == metrics.(names{k}), '%s: %.17g, JSON %.17g', ...
          names{k}, mine{s}.metrics.(names{k}), metrics.(names{k}));
  end
end
provenance = json_object(text, 'provenance');
check(strcmp(r.provenance.lamsa, json_string(provenance, 'lamsa')), 'provenance lamsa version');
roles = fieldnames(r.provenance.components);
check(numel(roles) == 5, '%d roles', numel(roles));
for k = 1:numel(roles)
  theirs = json_object(provenance, roles{k});
  mine = r.provenance.components.(roles{k});
  check(strcmp(mine.plugin, json_string(theirs, 'plugin')) && ...
        strcmp(mine.version, json_string(theirs, 'version')), '%s: plugin', roles{k});
  params = json_numbers(json_object(theirs, 'parameters'));
  check(isequal(fieldnames(mine.parameters), fieldnames(params)), '%s: parameter names', roles{k});
  names = fieldnames(params);
  for p = 1:numel(names)
    got = mine.parameters.(names{p});
    check(isequaln(got, params.(names{p})), '%s.%s: %.17g, JSON %.17g', roles{k}, names{p}, got, ...
          params.(names{p}));
  end
end
solver = json_numbers(json_object(provenance, 'solver'));
check(isequal(r.provenance.solver, solver), 'solver settings differ from JSON');
check(isinf(r.provenance.components.loading_motor.parameters.v_max), 'v_max = Inf read back');
check(strcmp(r.series.phase{1}, 'unlatching') && strcmp(r.series.phase{end}, 'actuation'), ...
      'LaMSA phases %s ... %s', r.series.phase{1}, r.series.phase{end});
check(all(strcmp(r.direct.series.phase, 'direct')), 'direct phases');
quiet = lamsa_run(table_a1, struct('series', false));
check(~isfield(quiet, 'series') && ~isfield(quiet.direct, 'series'), 'series off');

%% The Fig. 3 sweep: the reference's P_max, and bit for bit the command's CSV.
s = lamsa_sweep(fig3);
check(numel(s.point) == 2 * 2 * 41 && all(strcmp(s.lamsa_status, 'ok')), 'Fig. 3 sweep points');
check(any(isinf(s.loading_motor_v_max)) && any(isinf(s.loading_motor_r_act)), 'Inf on the axes');
[ref, ref_header] = read_csv(fullfile(root, 'tests', 'reference', 'fig3.csv'));
motors = {'direct_fv+act_P_max', 5, 200; 'direct_act_only_P_max', Inf, 200; ...
          'direct_fv_only_P_max', 5, Inf};
for i = 1:numel(ref)
  value = @(name) str2double(ref{i}{column_of(ref_header, name)});
  mass = value('load_mass');
  at = @(v_max, r_act) find(abs(s.load_mass - mass) <= 1e-12 * mass & ...
                            s.loading_motor_v_max == v_max & s.loading_motor_r_act == r_act);
  check_close(s.lamsa_P_max(at(5, 200)), value('lamsa_P_max'), sprintf('fig3 row %d LaMSA', i));
  for m = 1:size(motors, 1)
    k = at(motors{m, 2}, motors{m, 3});
    check(numel(k) == 1, 'fig3 row %d: %d points for %s', i, numel(k), motors{m, 1});
    check_close(s.direct_P_max(k), value(motors{m, 1}), sprintf('fig3 row %d %s', i, motors{m, 1}));
  end
end
same_as_cli(s, fig3, lamsa_exe);

%% A coupled parameter and a point out of range: the columns and cells of
%% the command's CSV, 'bad_parameter' with a warning.
coupled = [tempname() '.yaml'];
f = fopen(coupled, 'w');
fputs(f, strjoin({'name: coupled', ...
  'loading_motor: {plugin: hill_muscle, F_max: 20, v_max: 5, L_opt: 0.01, r_act: 200}', ...
  'unlatching_motor: {plugin: linear_motor, F_max: 0.25, v_max: 1, range: 0.005}', ...
  'spring: {plugin: exponential_spring, k0: 2000, l_c: 0.010, F_max: 20, mass: 2.0e-5}', ...
  'latch: {plugin: rounded_latch, radius: "= 2.0e-4 * s", mass: 0.003}', ...
  'load: {plugin: point_mass, mass: 0.01}', 'sweep: {s: [1, -1, 2]}', ''}, "\n"));
fclose(f);
lastwarn('');
s = lamsa_sweep(coupled);
[message, id] = lastwarn();
check(strcmp(id, 'lamsa:warning') && ~isempty(strfind(message, 'latch.radius')), ...
      'warning %s: %s', id, message);
check(isequal(s.s, [1; -1; 2]) && s.latch_radius(1) == 2.0e-4 && isnan(s.latch_radius(2)), ...
      'the coupled column');
check(isequal(s.lamsa_status, {'ok'; 'bad_parameter'; 'ok'}), 'statuses of the coupled sweep');
same_as_cli(s, coupled, lamsa_exe);
delete(coupled);

%% A sweep variable named as another column: its field gets _2.
f = fopen(coupled, 'w');
fputs(f, strrep(fileread(table_a1), 'mass: 0.003}', 'mass: "= 0.003 * point"}'));
fputs(f, sprintf('\nsweep: {point: [1, 2]}\n'));
fclose(f);
s = lamsa_sweep(coupled);
delete(coupled);
check(isequal(s.point, [0; 1]) && isequal(s.point_2, [1; 2]) && ...
      isequal(s.latch_mass, [0.003; 0.006]), 'the sweep variable "point"');

%% A bad model: lamsa:model, the message at FILE:LINE:COL of the bad value.
bad = [tempname() '.yaml'];
lines = strsplit(fileread(table_a1), "\n");
at_line = find(~cellfun(@isempty, strfind(lines, 'radius: 2.0e-4')));
lines{at_line} = strrep(lines{at_line}, 'radius: 2.0e-4', 'radius: -2.0e-4');
at_column = strfind(lines{at_line}, '-2.0e-4');
f = fopen(bad, 'w'); fputs(f, strjoin(lines, "\n")); fclose(f);
for fn = {@lamsa_run, @lamsa_sweep}
  try
    fn{1}(bad);
    check(false, '%s of a bad model did not fail', func2str(fn{1}));
  catch e
    check(strcmp(e.identifier, 'lamsa:model'), 'identifier %s', e.identifier);
    where = sprintf('%s:%d:%d: error: ', bad, at_line, at_column);
    check(~isempty(strfind(e.message, where)), 'message "%s" lacks "%s"', e.message, where);
  end
end
delete(bad);

%% Values with units (docs/model-format.md 4.1): '1 g' is the reference's
%% 0.001 kg row; a unit of another dimension is an error naming both units.
for i = 1:numel(rows)
  row = rows{i};
  value = @(name) str2double(row{column_of(header, name)});
  if value('load_mass') ~= 0.001 || value('r_act') ~= 200 || value('v_max') ~= 5, continue; end
  r = lamsa_run(table_a1, 'load.mass', '1 g');
  check(strcmp(r.status, 'ok'), 'load.mass = 1 g: %s', r.status);
  check_close(r.metrics.v_to, value('lamsa_v_to'), 'v_to at 1 g');
  check_close(r.direct.metrics.v_to, value('direct_v_to'), 'direct v_to at 1 g');
end
try
  lamsa_run(table_a1, 'load.mass', '3 mm');
  check(false, 'load.mass = 3 mm did not fail');
catch e
  check(strcmp(e.identifier, 'lamsa:model'), 'identifier %s', e.identifier);
  check(~isempty(strfind(e.message, '''mm''')) && ~isempty(strfind(e.message, 'kg')), ...
        'message "%s" lacks the units', e.message);
end

%% Bad arguments: lamsa:usage.
calls = {{table_a1, 'load.mass'}, {table_a1, 'load.mass', [1 2]}, {42}, ...
         {table_a1, struct('colour', 1)}, {table_a1, 'load.mass', NaN}};
for k = 1:numel(calls)
  try
    lamsa_run(calls{k}{:});
    check(false, 'bad call %d did not fail', k);
  catch e
    check(strcmp(e.identifier, 'lamsa:usage'), 'bad call %d: %s (%s)', k, e.identifier, e.message);
  end
end
printf('test_lamsa: all checks passed\n');
