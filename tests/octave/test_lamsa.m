% test_lamsa.m — the MEX functions lamsa_run and lamsa_sweep under
% octave-cli (tests/octave/meson.build gives the environment): Table A1's
% metrics against tests/reference/table-a1.csv, equal to `lamsa run --json`
% for the same model, the time series ending at take-off, the Fig. 3 sweep
% against tests/reference/fig3.csv and equal to `lamsa sweep`'s CSV, as is
% a sweep with a coupled parameter and a point out of range, a bad model
% raising lamsa:model at its FILE:LINE:COL, ∞ in and out, bad arguments.
% The .mat files of `lamsa run -o DIR --format mat` and `lamsa sweep -o
% FILE.mat`, loaded by load(): equal to the MEX functions' structs and, cell
% for cell and bit for bit, to the CSV files, JSON and record of the same
% runs, their units those of the CSV headers; Table A1 against the
% reference, a stuck latch and a crashed plugin (--isolate).  Any failed
% check is an error: octave-cli exits non-zero.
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

% `lamsa sweep MODEL -o FILE.mat`, loaded: its sweep is s (lamsa_sweep's
% struct) and cell for cell the command's CSV (same_as_cli), its units
% those of the CSV's header, its provenance the fingerprint and grid of the
% CSV's record FILE.csv.provenance.json.
function same_mat_as_cli(s, model, lamsa_exe)
  mat_file = [tempname() '.mat'];
  [rc, text] = system(sprintf('"%s" sweep "%s" -o "%s" --quiet 2>&1', lamsa_exe, model, mat_file));
  check(rc == 0, 'lamsa sweep -o FILE.mat failed: %s', text);
  m = load(mat_file);
  delete(mat_file);
  check(isequal(fieldnames(m), {'model'; 'sweep'; 'units'; 'provenance'}), 'the .mat variables');
  check(isequaln(m.sweep, s), 'the .mat sweep differs from the struct of lamsa_sweep');
  same_as_cli(m.sweep, model, lamsa_exe);
  csv_file = [tempname() '.csv'];
  [rc, text] = system(sprintf('"%s" sweep "%s" -o "%s" --quiet 2>&1', lamsa_exe, model, csv_file));
  check(rc == 0, 'lamsa sweep failed: %s', text);
  [~, header] = read_csv(csv_file);
  record = fileread([csv_file '.provenance.json']);
  delete(csv_file);
  delete([csv_file '.provenance.json']);
  fields = fieldnames(m.units);
  check(isequal(fields, fieldnames(s)), 'the fields of units are not the columns');
  for k = 1:numel(header)
    unit = regexp(header{k}, ' \[(.*)\]$', 'tokens', 'once');
    if isempty(unit), unit = {''}; end
    check(strcmp(m.units.(fields{k}), unit{1}), 'unit of %s: %s', header{k}, m.units.(fields{k}));
  end
  check(strcmp(m.provenance.fingerprint, json_string(record, 'fingerprint')), 'fingerprint');
  check(m.provenance.sweep.points == numel(s.point), 'points');
  axes = regexp(record, ['"name": "([^"]*)", "column": "([^"]*)", "unit": "([^"]*)", ' ...
                         '"kind": "(\w+)", "count": \d+, "values": \[([^\]]*)\]'], 'tokens');
  check(numel(axes) == numel(m.provenance.sweep.axes), '%d axes', numel(m.provenance.sweep.axes));
  for k = 1:numel(axes)
    mine = m.provenance.sweep.axes(k);
    values = str2double(strrep(strsplit(axes{k}{5}, ', '), '"', ''));
    check(strcmp(mine.name, axes{k}{1}) && strcmp(mine.column, axes{k}{2}) && ...
          strcmp(mine.unit, axes{k}{3}) && strcmp(mine.kind, axes{k}{4}) && ...
          isequal(mine.values, values(:)), 'axis %d (%s) differs from the record', k, mine.name);
  end
  coupled = regexp(record, '"unit": "([^"]*)", "expression": "([^"]*)"', 'tokens');
  check(numel(coupled) == numel(m.provenance.sweep.coupled), 'coupled parameters');
  for k = 1:numel(coupled)
    check(strcmp(m.provenance.sweep.coupled(k).expression, coupled{k}{2}), 'expression %d', k);
  end
end

% DIR/lamsa.mat of `lamsa run ARGS -o DIR --format mat`, loaded, and the
% text of metrics.json and the directory of `lamsa run ARGS -o DIR2`.
function [m, json, csv_dir] = run_both(lamsa_exe, args)
  mat_dir = tempname();
  csv_dir = tempname();
  [rc, text] = system(sprintf('"%s" run %s -o "%s" --format mat 2>&1', lamsa_exe, args, mat_dir));
  check(rc == 0, 'lamsa run --format mat failed: %s', text);
  m = load(fullfile(mat_dir, 'lamsa.mat'));
  check(isequal(fieldnames(m), {'model'; 'lamsa'; 'direct'; 'provenance'; 'units'}), ...
        'the .mat variables');
  remove_directory(mat_dir);
  [rc, text] = system(sprintf('"%s" run %s -o "%s" 2>&1', lamsa_exe, args, csv_dir));
  check(rc == 0, 'lamsa run -o failed: %s', text);
  json = fileread(fullfile(csv_dir, 'metrics.json'));
end

function remove_directory(dir)
  confirm_recursive_rmdir(false, 'local');
  rmdir(dir, 's');
end

% m, a loaded lamsa.mat, is cell for cell metrics.json (json) and the
% time-series CSV files in csv_dir: statuses, reasons, loading limits,
% every metric bit for bit, every series column (its name and unit the
% CSV header's), the provenance.
function same_run_as_cli(m, json, csv_dir)
  check(strcmp(m.model, json_string(json, 'model')), 'model %s', m.model);
  systems = {'lamsa', 'direct'};
  for s = 1:2
    mine = m.(systems{s});
    theirs = json_object(json, systems{s});
    check(strcmp(mine.status, json_string(theirs, 'status')), '%s status', systems{s});
    if strcmp(mine.status, 'ok')
      check(isempty(mine.reason), '%s: a reason for ok', systems{s});
    else
      check(strcmp(mine.reason, json_string(theirs, 'message')), '%s reason', systems{s});
    end
    if isempty(strfind(theirs, '"loading_limit"'))
      check(isempty(mine.loading_limit), '%s loading_limit', systems{s});
    else
      check(strcmp(mine.loading_limit, json_string(theirs, 'loading_limit')), 'loading_limit');
    end
    metrics = json_numbers(json_object(theirs, 'metrics'));
    names = fieldnames(mine.metrics);
    finite = names(cellfun(@(n) isfinite(mine.metrics.(n)), names));
    check(isequal(sort(finite), sort(fieldnames(metrics))), '%s metric names', systems{s});
    for k = 1:numel(finite)
      check(mine.metrics.(finite{k}) == metrics.(finite{k}), '%s.%s: %.17g, JSON %.17g', ...
            systems{s}, finite{k}, mine.metrics.(finite{k}), metrics.(finite{k}));
    end
    [rows, header] = read_csv(fullfile(csv_dir, sprintf('timeseries-%s.csv', systems{s})));
    columns = fieldnames(mine.series);
    check(numel(columns) == numel(header), '%s: %d series columns', systems{s}, numel(columns));
    for k = 1:numel(header)
      name = regexprep(header{k}, ' \[.*\]$', '');
      unit = regexp(header{k}, ' \[(.*)\]$', 'tokens', 'once');
      if isempty(unit), unit = {''}; end
      check(strcmp(columns{k}, name), 'series column %d is %s, CSV %s', k, columns{k}, header{k});
      check(strcmp(m.units.series.(name), unit{1}), 'unit of %s', header{k});
      column = mine.series.(name);
      check(numel(column) == numel(rows) && size(column, 2) == 1, '%s: %d rows', name, ...
            numel(column));
      for i = 1:numel(rows)
        if iscell(column)
          check(strcmp(column{i}, rows{i}{k}), '%s(%d)', name, i);
        else
          check(isequaln(column(i), str2double(rows{i}{k})), '%s(%d): %.17g, CSV %s', ...
                name, i, column(i), rows{i}{k});
        end
      end
    end
  end
  provenance = json_object(json, 'provenance');
  for key = {'lamsa', 'abi', 'fingerprint', 'model_file'}
    check(strcmp(m.provenance.(key{1}), json_string(provenance, key{1})), 'provenance.%s', key{1});
  end
  solver = json_object(provenance, 'solver');
  check(strcmp(m.provenance.solver.method, json_string(solver, 'method')), 'solver method');
  numbers = json_numbers(solver);
  for key = fieldnames(numbers)'
    check(m.provenance.solver.(key{1}) == numbers.(key{1}), 'solver.%s', key{1});
  end
  roles = fieldnames(m.provenance.components);
  check(numel(roles) == 5, '%d roles', numel(roles));
  for k = 1:numel(roles)
    theirs = json_object(provenance, roles{k});
    mine = m.provenance.components.(roles{k});
    for key = {'plugin', 'version', 'abi', 'file'}
      check(strcmp(mine.(key{1}), json_string(theirs, key{1})), '%s.%s', roles{k}, key{1});
    end
    params = json_numbers(json_object(theirs, 'parameters'));
    check(isequal(fieldnames(mine.parameters), fieldnames(params)), '%s parameters', roles{k});
    check(isequal(fieldnames(m.units.parameters.(roles{k})), fieldnames(params)), ...
          '%s parameter units', roles{k});
    for name = fieldnames(params)'
      check(isequaln(mine.parameters.(name{1}), params.(name{1})), '%s.%s', roles{k}, name{1});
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
  if s == 1, limit = json_string(theirs, 'loading_limit'); else, limit = ''; end
  check(strcmp(mine{s}.loading_limit, limit), 'loading_limit %s', mine{s}.loading_limit);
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
same_mat_as_cli(s, fig3, lamsa_exe);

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
check(iscellstr(s.lamsa_loading_limit) && isempty(s.lamsa_loading_limit{2}) && ...
      ~isempty(s.lamsa_loading_limit{1}), 'loading limits of the coupled sweep');
same_as_cli(s, coupled, lamsa_exe);
same_mat_as_cli(s, coupled, lamsa_exe);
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
%% lamsa run -o DIR --format mat: cell for cell the CSV files and
%% metrics.json of the same run, ∞ (v_max) given; a stuck latch; Table A1
%% against the reference; the MEX function's struct.
for args = {'--set loading_motor.v_max=.inf', '--set latch.mu=0.1'}
  [m, json, csv_dir] = run_both(lamsa_exe, sprintf('"%s" %s', table_a1, args{1}));
  same_run_as_cli(m, json, csv_dir);
  remove_directory(csv_dir);
end
check(strcmp(m.lamsa.status, 'latch_stuck') && ~isempty(m.lamsa.reason) && ...
      ~isfield(m.lamsa.metrics, 't_to'), 'the stuck latch: %s', m.lamsa.status);
[m, json, csv_dir] = run_both(lamsa_exe, sprintf('"%s"', table_a1));
remove_directory(csv_dir);
[rows, header] = read_csv(fullfile(root, 'tests', 'reference', 'table-a1.csv'));
row = rows{cellfun(@(r) str2double(r{1}) == 0.01 && strcmp(r{2}, 'fv+act'), rows)};
for k = 1:numel(header)
  parts = regexp(header{k}, '^(lamsa|direct)_(.*)$', 'tokens', 'once');
  if isempty(parts), continue; end
  check_close(m.(parts{1}).metrics.(parts{2}), str2double(row{k}), ['lamsa.mat ' header{k}]);
end
r = lamsa_run(table_a1);
check(isequaln(m.lamsa.metrics, r.metrics) && isequaln(m.direct.metrics, r.direct.metrics) && ...
      isequaln(m.lamsa.series, r.series) && isequaln(m.direct.series, r.direct.series), ...
      'lamsa.mat differs from lamsa_run');
check(isequaln(m.provenance.components, r.provenance.components), 'provenance vs lamsa_run');
check(strcmp(m.units.metrics.v_to, 'm/s') && strcmp(m.units.metrics.t_to, 's') && ...
      strcmp(m.units.parameters.load.mass, 'kg') && strcmp(m.units.parameters.spring.k0, 'N/m'), ...
      'units (docs/components.md, model.md §7)');

%% --isolate with a plugin that crashes: plugin_failed, no metrics, an
%% empty series; the other system's result as without the crash.
crashing = [tempname() '.yaml'];
f = fopen(crashing, 'w');
fputs(f, strrep(fileread(fullfile(root, 'tests', 'plugins', 'broken', 'failing', 'model.yaml')), ...
                'SPRING', 'segfault_spring'));
fclose(f);
[m, json, csv_dir] = run_both(lamsa_exe, sprintf('"%s" --isolate --set spring.crash=1 --plugin-path "%s"', ...
                                                 crashing, getenv('LAMSA_FAILING_PLUGIN_DIR')));
same_run_as_cli(m, json, csv_dir);
remove_directory(csv_dir);
delete(crashing);
check(strcmp(m.lamsa.status, 'plugin_failed') && isempty(fieldnames(m.lamsa.metrics)) && ...
      isempty(m.lamsa.series.t) && iscell(m.lamsa.series.phase), 'the crashed system');
check(strcmp(m.direct.status, 'ok') && numel(m.direct.series.t) > 10, 'the other system');
%% Text beyond ASCII (a model name, a character beyond U+FFFF too): the
%% same characters as the JSON's UTF-8 (the .mat keeps UTF-16, as MATLAB).
named = [tempname() '.yaml'];
f = fopen(named, 'w');
fputs(f, strrep(fileread(table_a1), 'name: Cook et al. 2022, Table A1', 'name: "Küken – 🦐"'));
fclose(f);
[m, json, csv_dir] = run_both(lamsa_exe, sprintf('"%s"', named));
same_run_as_cli(m, json, csv_dir);
remove_directory(csv_dir);
delete(named);
check(strcmp(m.model, 'Küken – 🦐'), 'the model name: %s', m.model);
printf('test_lamsa: all checks passed\n');
