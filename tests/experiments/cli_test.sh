#!/usr/bin/env bash
# End-to-end checks of the apibrm command line: the default experiment, reproducibility
# (same seed → identical files), bad input (exit 2, one line on stderr naming the key or line,
# nothing written), and `apibrm svr` producing a model that svm-predict reads.
# usage: cli_test.sh APIBRM_BINARY SOURCE_DIR
set -u
bin=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
fail=0
check() { if eval "$2"; then echo "ok   $1"; else echo "FAIL $1"; fail=1; fi; }

# --- the default experiment
"$bin" run --out default > out.txt 2> err.txt; rc=$?
check "default run exits 0" '[ $rc -eq 0 ]'
check "default run writes its files" '[ -s default/manifest.json ] && [ -s default/q_values.csv ] && [ -s default/iterations.csv ]'
check "q_values.csv header" '[ "$(head -1 default/q_values.csv)" = "state,action,q_learned,q_exact_learned_policy,q_exact_optimal,greedy_learned,greedy_optimal" ]'
check "q_values.csv has 16 rows" '[ $(($(wc -l < default/q_values.csv) - 1)) -eq 16 ]'
check "summary names the learned policy" 'grep -q "learned policy" out.txt'

# apibrm compare: two learners, two seeds, one folder with the table, the summary and every run.
"$bin" compare --algorithms api_brm,lspi --seeds 1-2 --out cmp > cmp.txt 2> cmperr.txt; rc=$?
check "compare exits 0 with one progress line per run" '[ $rc -eq 0 ] && [ $(grep -c "^compare: \[" cmperr.txt) -eq 4 ]'
check "compare writes its table, summary and runs" '[ $(wc -l < cmp/comparison.csv) -eq 5 ] && [ -s cmp/summary.md ] && [ -s cmp/runs/lspi-seed2/q_values.csv ] && [ -s cmp/data/seed-1.transitions.csv ]'
check "compare prints the summary table" 'grep -q "| lspi | offline | 2/2" cmp.txt'
"$bin" compare --algorithms api_brm --seeds 1 --out cmp > /dev/null 2> cmperr.txt; rc=$?
check "compare into an existing folder: exit 2 before any run, the folder kept" '[ $rc -eq 2 ] && [ $(wc -l < cmperr.txt) -eq 1 ] && ! grep -q "^compare: \[" cmperr.txt && [ -s cmp/comparison.csv ]'
check "shipped config runs" '"$bin" run "$src/experiments/configs/chain_walk_8.toml" --out shipped > /dev/null'
check "--set per_transition runs" '"$bin" run --set api.formulation=per_transition --out per > /dev/null'

# --- online (Method-2), growth (Method-3), offline on the incremental solver
check "online config runs" '"$bin" run "$src/experiments/configs/chain_walk_8_online.toml" --out online > /dev/null'
check "learning_curve.csv header" '[ "$(head -1 online/learning_curve.csv)" = "sim_time_s,samples,score,balancing_steps,n_support,support_fraction,wall_s,step,n_margin,n_error,kkt_violation,exploration,loss,exact_q_gap" ]'
check "learning_curve.csv: a row every K_P = 10 steps" '[ $(($(wc -l < online/learning_curve.csv) - 1)) -eq 100 ]'
check "tolerance solver with check_exact: the Q-hat gap in every row" '"$bin" run "$src/experiments/configs/chain_walk_8_online.toml" --set online.solver=tolerance --set online.check_exact=true --out tol > /dev/null && [ $(cut -d, -f14 tol/learning_curve.csv | grep -c "[0-9]") -eq 100 ]'
check "growth config runs" '"$bin" run "$src/experiments/configs/chain_walk_8_growth.toml" --out growth > /dev/null && [ -s growth/q_values.csv ]'
check "offline on the incremental solver runs" '"$bin" run --set api.solver=incremental --out offinc > /dev/null && grep -q resolved_samples offinc/iterations.csv'
# the low-rank solver (DEVIATIONS I7): named in the summary and the manifest, beside the exact one
"$bin" run "$src/experiments/configs/chain_walk_8_online.toml" --set online.solver=low_rank --set online.check_exact=true --out lowrank > lowrank.txt
check "low-rank solver: the summary names it" 'grep -q "low-rank solver (16 landmarks of at most 1000" lowrank.txt'
check "low-rank solver: the manifest's solver, rank and agreement" 'grep -q "\"online_solver\": \"low_rank\"" lowrank/manifest.json && grep -q "\"rank_last\": 16" lowrank/manifest.json && grep -q "\"exact_agreement_last\": 1.0" lowrank/manifest.json'
"$bin" run "$src/experiments/configs/chain_walk_8_online.toml" --seed 3 --out on3a > /dev/null
"$bin" run "$src/experiments/configs/chain_walk_8_online.toml" --seed 3 --out on3b > /dev/null
check "online, same seed: identical q_values.csv" 'cmp -s on3a/q_values.csv on3b/q_values.csv'
check "online, same seed: identical learning curve but wall_s" '[ "$(cut -d, -f1-6,8- on3a/learning_curve.csv)" = "$(cut -d, -f1-6,8- on3b/learning_curve.csv)" ]'

check "pendulum online run (continuous) runs" '"$bin" run "$src/experiments/configs/inverted_pendulum_online.toml" --set online.steps=300 --set evaluation.every=100 --set evaluation.max_steps=20 --set evaluation.runs=1 --out pend > /dev/null'
check "pendulum online: scored at evaluation points" '[ $(cut -d, -f3 pend/learning_curve.csv | grep -c "[0-9]") -eq 3 ]'
APIBRM_PROGRESS=always "$bin" run "$src/experiments/configs/car_on_hill_growth.toml" --set online.steps=50 --set evaluation.max_steps=5 --out prog > prog.txt 2> progress.txt
check "progress bar on request: simulated time, samples, |S|" 'grep -q "\[#*\.*\] *[0-9]*% t [0-9.]*/5 s  samples [0-9]*  |S| [0-9]*" progress.txt'
check "progress bar: 100 % at the end, erased before the summary" 'grep -q "100%" progress.txt && grep -q "^  result: " prog.txt'
check "no progress bar when stderr is not a terminal" '[ ! -s err.txt ] || ! grep -q "%" err.txt'
check "pendulum online: sim_time_s in seconds (dt = 0.1)" '[ "$(tail -1 pend/learning_curve.csv | cut -d, -f1)" = "30" ]'

# --- reproducibility: same seed → identical files (manifest: all but timings and peak memory)
"$bin" run --seed 7 --out a > /dev/null && "$bin" run --seed 7 --out b > /dev/null
check "same seed: identical q_values.csv" 'cmp -s a/q_values.csv b/q_values.csv'
check "same seed: identical iterations.csv" 'cmp -s a/iterations.csv b/iterations.csv'
strip() { /usr/bin/python3 -c 'import json,sys; m=json.load(open(sys.argv[1])); m.pop("timings"); m.pop("peak_memory_kb"); print(json.dumps(m, sort_keys=True))' "$1"; }
check "same seed: identical manifest (but timings)" '[ "$(strip a/manifest.json)" = "$(strip b/manifest.json)" ]'
check "manifest records the seed" 'grep -q "\"seed\": 7" a/manifest.json'
"$bin" run --seed 8 --out c > /dev/null
check "another seed: other data" '! cmp -s a/iterations.csv c/iterations.csv'

# --- bad input: exit 2, one line naming the key, nothing left behind
bad() {  # name, expected text, args...
  local name=$1 text=$2; shift 2
  rm -rf badrun; "$bin" "$@" > /dev/null 2> err.txt; local rc=$?
  check "$name: exit 2" '[ $rc -eq 2 ]'
  check "$name: one line naming '$text'" '[ $(wc -l < err.txt) -eq 1 ] && grep -qF -- "$text" err.txt'
  check "$name: no run folder" '[ ! -e badrun ] && [ -z "$(ls -A | grep tmp-)" ]'
}
bad "check truth off the circle" "check truth knows the circle only" check truth --out badrun
bad "check truth: a bad policy" "--policy = action:3" check truth "$src/experiments/configs/checks/circle.toml" --policy action:3 --out badrun
bad "check truth: kernel.b out of range" "kernel.b" check truth "$src/experiments/configs/checks/circle.toml" --set kernel.b=0.5 --out badrun
bad "check truth: a von Mises law too concentrated" "domain.init_concentration" check truth "$src/experiments/configs/checks/circle.toml" --set domain.init_concentration=600 --out badrun
bad "check truth: a bad floor grid" "--floor-grid = 4,2" check truth "$src/experiments/configs/checks/circle.toml" --floor-n 100 --floor-grid 4,2 --out badrun
bad "check truth: the floor on the RBF kernel" "kernel.type" check truth "$src/experiments/configs/checks/circle.toml" --set kernel.type=rbf --floor-n 100 --out badrun
bad "check truth: domain.noise <= 0" "domain.noise" check truth "$src/experiments/configs/checks/circle.toml" --set domain.noise=0 --out badrun
bad "online.rank out of range" "online.rank" run "$src/experiments/configs/chain_walk_8_online.toml" --set online.solver=low_rank --set online.rank=0 --out badrun
bad "online.rank_tolerance out of range" "online.rank_tolerance" run "$src/experiments/configs/chain_walk_8_online.toml" --set online.solver=low_rank --set online.rank_tolerance=1.5 --out badrun
bad "unknown key" "svr.CC" run --set svr.CC=1 --out badrun
bad "wrong type" "svr.C: must be a number" run --set svr.C=abc --out badrun
bad "C <= 0" "svr.C" run --set svr.C=0 --out badrun
bad "negative threads" "--threads -1" run --threads -1 --out badrun
bad "unknown algorithm" "experiment.algorithm" run --set experiment.algorithm=sarsa --out badrun
bad "lsbrm online" "experiment.method" run "$src/experiments/configs/chain_walk_8_online.toml" --set experiment.algorithm=lsbrm --out badrun
bad "q_learning offline" "experiment.method" run --set experiment.algorithm=q_learning --out badrun
bad "q_learning step size" "q_learning.step_size" run "$src/experiments/configs/chain_walk_8_online.toml" --set experiment.algorithm=q_learning --set q_learning.step_size=2 --out badrun
bad "lspi lambda < 0" "lspi.lambda" run --set experiment.algorithm=lspi --set lspi.lambda=-1 --out badrun
bad "unknown basis" "lspi.basis" run --set experiment.algorithm=lsbrm --set lspi.basis=fourier --out badrun
bad "rbf grid of the wrong size" "lspi.rbf_low" run "$src/experiments/configs/offline/inverted_pendulum_lagoudakis_parr.toml" --set experiment.algorithm=lspi --set "lspi.rbf_low=[0]" --set "lspi.rbf_high=[1,1]" --set "lspi.rbf_counts=[3,3]" --out badrun
bad "fqi n_min < 2" "fqi.n_min" run --set experiment.algorithm=fqi_extra_trees --set fqi.n_min=1 --out badrun
bad "compare: bad seeds" "--seeds" compare --seeds 3-1 --out badrun
bad "compare: unknown algorithm" "--algorithms api_brm,sarsa: unknown algorithm 'sarsa'" compare --algorithms api_brm,sarsa --seeds 1 --out badrun
bad "compare: an algorithm twice" "--algorithms: lspi twice" compare --algorithms lspi,api_brm,lspi --seeds 1 --out badrun
# A misspelt method is refused by every command that reads a config (config/choices.h), not run as Method-2.
bad "run: misspelt method" 'experiment.method = "onlin"' run --set 'experiment.method="onlin"' --out badrun
bad "compare: misspelt method" 'experiment.method = "onlin"' compare --set 'experiment.method="onlin"' --algorithms api_brm,lspi --seeds 1 --out badrun
bad "sweep: misspelt method" 'experiment.method = "onlin"' sweep --set 'experiment.method="onlin"' --grid svr.C=1,10 --seeds 1 --out badrun
bad "config: misspelt method" 'experiment.method = "onlin"' config --set 'experiment.method="onlin"'
bad "config: unknown bias form" "svr.bias_coefficient" config --set 'svr.bias_coefficient="absorbin"'
bad "config: misspelt basis" 'lspi.basis = "rbf"' config --set 'lspi.basis="rbf"'
bad "config: misspelt sigma reading" "kernel.sigma_reading" config --set 'kernel.sigma_reading="weights"'
bad "config: misspelt formulation" "api.formulation" config --set 'api.formulation="merged"'
bad "config: misspelt action encoding" "kernel.action_encoding" config --set 'kernel.action_encoding="onehot"'
bad "compare: unknown behaviour" "sampling.behaviour" compare --algorithms lspi --seeds 1 --set 'sampling.behaviour="greedy"' --out badrun
bad "run: an integer key of 2^40" "sampling.episodes: must be at most 1e9" run --set sampling.episodes=1099511627776 --out badrun
bad "run: 1e8 transitions exceeded" "sampling.episodes x sampling.steps" run --set sampling.episodes=10000000 --set sampling.steps=100 --out badrun
bad "run: an LSPI grid beyond 1e7 nodes" "lspi.rbf_counts (their product)" run --set experiment.algorithm=lspi --set 'lspi.basis="rbf_grid"' --set 'lspi.rbf_counts=[10000,10000]' --set 'lspi.rbf_low=[0,0]' --set 'lspi.rbf_high=[1,1]' --out badrun
bad "reference: a grid beyond 1e7 nodes" "--nodes 10000,10000" reference "$src/experiments/configs/inverted_pendulum_online.toml" --nodes 10000,10000 --out badrun
bad "check mixing: level out of range" "--level" check mixing --input "$src/tests/golden/ar1.csv" --level 1.5 --out badrun
bad "check mixing: order 0" "--order = 0" check mixing --input "$src/tests/golden/ar1.csv" --order 0 --out badrun
bad "check mixing: unknown real estimator" "--real-estimator kde" check mixing --input "$src/tests/golden/ar1.csv" --real-estimator kde --out badrun
bad "check concentrability: nu samples beyond the limit" "--nu-samples" check concentrability --nu-samples 1000000000 --out badrun
bad "basis variable out of range" "lspi.variables" run --set experiment.algorithm=lspi --set "lspi.variables=[4]" --out badrun
bad "unknown online solver" "online.solver" run "$src/experiments/configs/chain_walk_8_online.toml" --set online.solver=fast --out badrun
bad "online tolerance <= 0" "online.tolerance" run "$src/experiments/configs/chain_walk_8_online.toml" --set online.solver=tolerance --set online.tolerance=0 --out badrun
bad "check_exact needs the tolerance solver" "online.check_exact" run "$src/experiments/configs/chain_walk_8_online.toml" --set online.check_exact=true --out badrun
bad "threads not a number" "--threads two" check rate --threads two --out badrun
bad "epsilon < 0" "svr.epsilon" run --set svr.epsilon=-0.5 --out badrun
bad "gamma = 1" "domain.gamma" run --set domain.gamma=1 --out badrun
bad "gamma < 0" "domain.gamma" run --set domain.gamma=-0.1 --out badrun
bad "unknown domain parameter" "domain.colour" run --set domain.colour=3 --out badrun
bad "missing config" "nonexistent.toml" run nonexistent.toml --out badrun
printf '[svr]\nC = 1\n[api]\niterations = = 4\n' > broken.toml
bad "TOML syntax" "broken.toml:4" run broken.toml --out badrun
printf '[svr]\nC = 1\nepsilonn = 0.1\n' > typo.toml
bad "unknown key in file" "svr.epsilonn" run typo.toml --out badrun
bad "unknown option" "--colour" run --colour --out badrun
bad "unknown method" "experiment.method" run --set experiment.method=sideways --out badrun
bad "K_P < 1" "online.policy_period" run --set experiment.method=online --set online.policy_period=0 --out badrun
bad "unknown solver" "api.solver" run --set api.solver=magic --out badrun
bad "unknown bias coefficient" "svr.bias_coefficient" run --set svr.bias_coefficient=halfway --out badrun
bad "unknown sigma reading" "kernel.sigma_reading" run --set kernel.sigma_reading=radius --out badrun
bad "unknown terminal reading" "api.terminal" run --set experiment.method=online --set api.terminal=never --out badrun
bad "unknown next-state policy (online)" "api.next_state_policy" run --set experiment.method=online --set api.next_state_policy=softmax --out badrun
bad "next-state epsilon out of range" "api.next_state_epsilon" run --set experiment.method=online --set api.next_state_policy=epsilon_greedy --set api.next_state_epsilon=1.5 --out badrun
bad "every_iteration not a boolean" "evaluation.every_iteration" run --set evaluation.every_iteration=3 --out badrun
check "online runs take the epsilon-greedy next-state policy" '"$bin" run "$src/experiments/configs/chain_walk_8_online.toml" --set api.next_state_policy=epsilon_greedy --out oneps > /dev/null 2>&1 && [ -s oneps/q_values.csv ]'
bad "missing transitions file" "nowhere.csv" run --set sampling.transitions=nowhere.csv --out badrun
check "offline run writes transitions.csv" '[ $(($(wc -l < default/transitions.csv) - 1)) -eq 1000 ] && head -1 default/transitions.csv | grep -q "^state,action,reward,next_state,terminal,episode,draw$"'
bad "check mixing: no such episode column" "--episode-column" check mixing --input default/transitions.csv --columns state --episode-column trial --out badrun
bad "check mixing: a bad --test-rate" "--test-rate 1,2" check mixing --input default/transitions.csv --columns state --test-rate 1,2 --out badrun
"$bin" run --set domain.name=inverted_pendulum --set sampling.episodes=20 --set sampling.steps=50 --set api.iterations=2 --set evaluation.runs=1 --set evaluation.max_steps=20 --set output.trajectory_steps=20 --out offpend > offpend.txt 2> err.txt; rc=$?
check "offline pendulum run is scored" '[ $rc -eq 0 ] && [ -s offpend/evaluation.csv ] && [ -s offpend/q_grid.csv ] && [ -s offpend/trajectory.csv ] && grep -q "\"score\"" offpend/manifest.json && grep -q "^  result: score" offpend.txt'
check "offline pendulum: iterations.csv has a row per iteration" '[ $(wc -l < offpend/iterations.csv) -eq 3 ]'
# the Lagoudakis & Parr offline config, small: every iteration scored, the last one with the run's score
"$bin" run "$src/experiments/configs/offline/inverted_pendulum_lagoudakis_parr.toml" --set sampling.episodes=40 --set api.iterations=3 --set evaluation.runs=1 --set evaluation.max_steps=30 --set output.trajectory_steps=30 --out lp > /dev/null 2> err.txt; rc=$?
check "offline L&P config: a score per iteration" '[ $rc -eq 0 ] && [ $(cut -d, -f17 lp/iterations.csv | grep -c "[0-9]") -eq 3 ]'
check "offline L&P config: iteration K scores as the run" '[ "$(tail -1 lp/iterations.csv | cut -d, -f17)" = "$(python3 -c "import json; print(format(json.load(open(\"lp/manifest.json\"))[\"results\"][\"score\"], \".12g\"))")" ]'
check "offline runs without evaluation.every_iteration leave the score columns empty" '[ -z "$(tail -1 offpend/iterations.csv | cut -d, -f17)" ]'
"$bin" run "$src/experiments/configs/offline/car_on_hill_iid.toml" --set sampling.episodes=300 --set api.iterations=2 --set output.trajectory_steps=30 --out cariid > /dev/null 2> err.txt; rc=$?
check "offline car config (i.i.d. one-step data): scored per iteration" '[ $rc -eq 0 ] && [ $(cut -d, -f17 cariid/iterations.csv | grep -c "[0-9]") -eq 2 ] && [ $(($(wc -l < cariid/transitions.csv) - 1)) -eq 300 ]'
"$bin" evaluate offpend/model.json --out offpend_eval > /dev/null 2> err.txt
check "evaluate reproduces an offline run's evaluation.csv" 'cmp -s offpend/evaluation.csv offpend_eval/evaluation.csv && [ ! -s err.txt ]'
"$bin" evaluate pend/model.json --out pend_eval > /dev/null 2> err.txt
check "evaluate reproduces an online run's evaluation.csv" 'cmp -s pend/evaluation.csv pend_eval/evaluation.csv'
"$bin" run "$src/experiments/configs/offline/inverted_pendulum_lagoudakis_parr.toml" --set experiment.algorithm=fqi_extra_trees --set sampling.episodes=40 --set fqi.trees=5 --set fqi.iterations=5 --set evaluation.runs=1 --set evaluation.max_steps=30 --set output.trajectory_steps=30 --out lpfqi > /dev/null 2>&1
"$bin" evaluate lpfqi/fqi_model.json --out lpfqi_eval > /dev/null 2> err.txt
check "evaluate re-grows fqi_model.json's trees and reproduces the run's evaluation.csv" 'cmp -s lpfqi/evaluation.csv lpfqi_eval/evaluation.csv && grep -q "\"algorithm\": \"fqi_extra_trees\"" lpfqi_eval/manifest.json'
rm lpfqi/transitions.csv
bad "evaluate fqi_model.json without its transitions.csv" "transitions.csv" evaluate lpfqi/fqi_model.json --out badrun
"$bin" reference "$src/experiments/configs/car_on_hill_online_local.toml" --nodes 41,41 --out ref_car > ref_out.txt 2> err.txt; rc=$?
check "reference: the car's grid VI is scored" '[ $rc -eq 0 ] && [ -s ref_car/evaluation.csv ] && [ -s ref_car/trajectory.csv ] && grep -q "result: score" ref_out.txt && grep -q grid_vi ref_car/manifest.json'
"$bin" reference "$src/experiments/configs/car_on_hill_online_local.toml" --nodes 41,41 --out ref_car2 > /dev/null 2>&1
check "reference: same seed, same evaluation.csv" 'cmp -s ref_car/evaluation.csv ref_car2/evaluation.csv'
bad "reference: unknown controller" "--controller pid" reference "$src/experiments/configs/car_on_hill_online_local.toml" --controller pid --out badrun
bad "reference: lqr has no car equilibrium" "--controller lqr" reference "$src/experiments/configs/car_on_hill_online_local.toml" --controller lqr --out badrun
bad "mixing-calibration: bootstrap out of range" "--bootstrap" check mixing-calibration --max-n 1000 --bootstrap -1 --out badrun
bad "config: unknown key" "svr.CC" config --set svr.CC=1
bad "evaluate: only evaluation keys" "--set svr.C=2" evaluate offpend/model.json --set svr.C=2 --out badrun
printf '{"format": "apibrm-model", "format_version": 7}' > old.json
bad "evaluate: another format version" "format version 7" evaluate old.json --out badrun
"$bin" check concentrability --set domain.name=inverted_pendulum --model offpend/model.json --m-max 2 --trajectories 200 --nu-samples 500 --bins 1,2 --out concmodel > /dev/null 2> err.txt
check "check concentrability --model: pi from the saved Q-hat" '[ -s concmodel/concentrability.csv ] && grep -q "\"model\": \"offpend/model.json\"" concmodel/manifest.json'
bad "check concentrability --model of another domain" "--model" check concentrability --model offpend/model.json --out badrun
"$bin" simulate inverted_pendulum --model offpend/model.json --state 0.1,0 --steps 5 --set noise=0 > simmodel.csv 2> err.txt; rc=$?
check "simulate --model rolls out the saved greedy policy" '[ $rc -eq 0 ] && [ $(wc -l < simmodel.csv) -ge 3 ] && [ $(wc -l < simmodel.csv) -le 7 ]'
bad "simulate --model needs --steps" "--steps" simulate inverted_pendulum --model offpend/model.json --state 0.1,0
bad "simulate --model of another domain" "a model of inverted_pendulum" simulate cart_pole --model offpend/model.json --state 0,0,0,0 --steps 3
bad "evaluation grid of the wrong dimension" "evaluation.grid_low" run --set experiment.method=online --set domain.name=car_on_hill --set 'evaluation.grid_low=[0]' --set 'evaluation.grid_high=[1]' --set 'evaluation.grid_counts=[2]' --out badrun
bad "slice of the wrong dimension" "output.slice_low" run --set experiment.method=online --set domain.name=car_on_hill --set 'output.slice_low=[0]' --out badrun
bad "trajectory start of the wrong dimension" "output.trajectory_start" run --set experiment.method=online --set domain.name=cart_pole --set 'output.trajectory_start=[0,0]' --out badrun
bad "negative snapshot time" "output.snapshot_times" run --set experiment.method=online --set domain.name=car_on_hill --set 'output.snapshot_times=[-1]' --out badrun
bad "bicycle random_psi not 0/1" "domain.random_psi" run --set experiment.method=online --set domain.name=bicycle_ride --set domain.random_psi=2 --out badrun
bad "car init_noise < 0" "domain.init_noise" run --set experiment.method=online --set domain.name=car_on_hill --set domain.init_noise=-1 --out badrun
"$bin" run --out default > /dev/null 2> err.txt; rc=$?
check "existing --out: exit 2, kept" '[ $rc -eq 2 ] && grep -q "already exists" err.txt && [ -s default/q_values.csv ]'

# --- apibrm check mixing
printf 'x,y\n' > ar.csv
awk 'BEGIN { srand(3); x = 0; for (t = 0; t < 4000; t++) { s = 0; for (k = 0; k < 12; k++) s += rand(); x = 0.6 * x + (s - 6) * 0.8; printf "%.6f,%d\n", x, t % 2 } }' >> ar.csv
"$bin" check mixing --input ar.csv --columns x --max-lag 4 --bootstrap 20 --out mix1 > mix.txt 2> err.txt; rc=$?
check "check mixing exits 0" '[ $rc -eq 0 ] && [ ! -s err.txt ]'
check "check mixing writes mixing.csv, mixing_fit.csv, manifest.json" '[ -s mix1/mixing.csv ] && [ -s mix1/mixing_fit.csv ] && [ -s mix1/manifest.json ]'
check "mixing.csv header and one row per lag" '[ "$(head -1 mix1/mixing.csv)" = "lag,beta_hat,ci_low,ci_high,beta_corrected" ] && [ $(wc -l < mix1/mixing.csv) -eq 5 ]'
check "check mixing summary has a result line" 'grep -q "^  result: " mix.txt'
"$bin" check mixing --input ar.csv --columns x --max-lag 4 --bootstrap 20 --out mix2 > /dev/null
check "check mixing: same seed, same files" 'cmp -s mix1/mixing.csv mix2/mixing.csv && cmp -s mix1/mixing_fit.csv mix2/mixing_fit.csv'
printf 'x\n0.1\n0.2\nabc\n' > badnum.csv
bad "check mixing: non-numeric cell" "badnum.csv:4" check mixing --input badnum.csv --out badrun
bad "check mixing: unknown column" "no column 'z'" check mixing --input ar.csv --columns z --out badrun
bad "check mixing: no --input" "--input" check mixing --out badrun
printf 'x\n0.1\n0.2\n0.3\n' > short.csv
bad "check mixing: path too short" "too few" check mixing --input short.csv --max-lag 3 --out badrun
bad "check mixing: bad --max-lag" "--max-lag" check mixing --input ar.csv --max-lag 0 --out badrun
bad "check: unknown check" "check nonsense" check nonsense

# --- apibrm check bound
"$bin" check bound --max-k 3 --out bound1 > bound.txt 2> err.txt; rc=$?
check "check bound exits 0" '[ $rc -eq 0 ] && [ ! -s err.txt ]'
check "check bound: bound.csv with one row per K" '[ $(wc -l < bound1/bound.csv) -eq 4 ] && head -1 bound1/bound.csv | grep -q "^K,loss,"'
check "check bound: a result line" 'grep -q "^  result: the bound" bound.txt'
bad "check bound on a continuous domain" "domain.name" check bound --set domain.name=car_on_hill --out badrun
bad "check bound: --max-k 0" "--max-k" check bound --max-k 0 --out badrun

# --- apibrm check rate
"$bin" check rate --n-min 40 --n-max 160 --reps 3 --bootstrap 50 --out rate1 > rate.txt 2> err.txt; rc=$?
check "check rate exits 0" '[ $rc -eq 0 ] && [ ! -s err.txt ]'
check "check rate: rate.csv has n x reps rows, rate_fit.csv five (the residual, the loss, the exact evaluation error on a finite domain; the squares of the first and last), rate_local.csv two sizes' steps for each" '[ $(wc -l < rate1/rate.csv) -eq 10 ] && [ $(wc -l < rate1/rate_fit.csv) -eq 6 ] && [ $(wc -l < rate1/rate_local.csv) -eq 11 ]'
check "check rate: a result line" 'grep -q "^  result: Bellman-residual slope" rate.txt'
bad "check rate: lambda rule without alpha" "--alpha" check rate --c-rule lambda --out badrun
"$bin" check rate "$src/experiments/configs/checks/inverted_pendulum_rate.toml" --n-min 40 --n-max 80 --reps 2 --points 50 --bootstrap 20 --out rate2 > rate2.txt 2> err.txt; rc=$?
check "check rate on the pendulum exits 0" '[ $rc -eq 0 ] && [ ! -s err.txt ]'
check "check rate on the pendulum: estimated residuals with half-widths, no loss" '[ $(wc -l < rate2/rate.csv) -eq 5 ] && awk -F, "NR>1 && (\$5 <= 0 || \$6 <= 0 || \$7 != \"\") {bad=1} END {exit bad}" rate2/rate.csv'
check "check rate on the pendulum: the loss is not checkable" 'grep -q "not checkable" rate2.txt'
bad "check rate: lambda rule on a continuous domain needs --h-norm2" "--h-norm2" check rate "$src/experiments/configs/checks/inverted_pendulum_rate.toml" --c-rule lambda --alpha 0.5 --out badrun
bad "check rate: --draws 1" "--draws" check rate --draws 1 --out badrun
"$bin" check rate "$src/experiments/configs/checks/inverted_pendulum_rate.toml" --set api.iterations=2 --reference-box -1.5708:1.5708,-12.57:12.57 --reference-nodes 11 --loss-states 5 --loss-rollouts 2 --n-min 40 --n-max 80 --reps 2 --points 50 --bootstrap 20 --out rate3 > rate3.txt 2> err.txt; rc=$?
check "check rate with a reference grid exits 0" '[ $rc -eq 0 ] && [ ! -s err.txt ]'
check "check rate with a reference grid: a loss per run and its slope" 'awk -F, "NR>1 && \$6 == \"\" {bad=1} END {exit bad}" rate3/rate.csv && grep -q "^  loss against a grid Q\*" rate3.txt && grep -q "^loss,-\?[0-9]" rate3/rate_fit.csv'
bad "check rate: a reference grid needs its box" "--reference-box" check rate "$src/experiments/configs/checks/inverted_pendulum_rate.toml" --reference-nodes 11 --out badrun
bad "check rate: reference box of the wrong dimension" "--reference-box" check rate "$src/experiments/configs/checks/inverted_pendulum_rate.toml" --reference-nodes 11 --reference-box 0:1 --out badrun
bad "check rate: no reference grid on a finite domain" "--reference-nodes" check rate --reference-nodes 11 --out badrun

# --- apibrm check capacity
"$bin" check capacity --n 200 --out cap1 > cap.txt 2> err.txt; rc=$?
check "check capacity exits 0" '[ $rc -eq 0 ] && [ ! -s err.txt ]'
check "check capacity: an effective-dimension fit for the base Gram matrix, a row for the Bellman one" 'grep -q "^base,200,effective-dimension," cap1/capacity_fit.csv && grep -q "^bellman," cap1/capacity_fit.csv'
check "check capacity: as many base eigenvalues as pivots, descending" '[ $(grep -c "^base," cap1/capacity_spectrum.csv) -eq $(grep "^base," cap1/capacity_fit.csv | cut -d, -f13) ] && grep "^base," cap1/capacity_spectrum.csv | cut -d, -f3 | sort -g -r -c'
check "check capacity: N(lambda) at 9 points per kernel below n = 2048" '[ $(grep -c "^base,200," cap1/capacity_dimension.csv) -eq 9 ] && grep -q "not judged" cap1/capacity_fit.csv'
"$bin" check capacity --method window --n 200 --replicates 5 --out cap2 > /dev/null 2> err.txt; rc=$?
check "check capacity --method window: 200 base eigenvalues, descending, a spread" '[ $rc -eq 0 ] && [ $(grep -c "^base," cap2/capacity_spectrum.csv) -eq 200 ] && grep "^base," cap2/capacity_spectrum.csv | cut -d, -f3 | sort -g -r -c && grep -q "^base,200,window,.*,spread," cap2/capacity_fit.csv'
bad "check capacity: an unknown method" "--method" check capacity --method dense --out badrun
bad "check capacity: --n beyond the window's dense eigenproblem" "--n" check capacity --method window --n 30000 --out badrun
bad "check capacity: --max-rank out of range" "--max-rank" check capacity --max-rank 4 --out badrun
bad "check capacity: --n too small" "--n" check capacity --n 5 --out badrun
bad "check capacity: unknown option" "--bins" check capacity --bins 3 --out badrun

# --- apibrm check coverage
"$bin" check coverage --estimator rate,residual --n 640 --reps 20 --out cov1 --threads 1 > cov.txt 2> err.txt; rc=$?
check "check coverage exits 0" '[ $rc -eq 0 ] && [ ! -s err.txt ]'
check "check coverage: coverage.csv header and 3 rows" '[ "$(head -1 cov1/coverage.csv)" = "estimator,case,parameter,n,nominal,reps,truth,coverage,wilson_low,wilson_high,mean_width,mean_bias,failed" ] && [ $(wc -l < cov1/coverage.csv) -eq 4 ]'
"$bin" check coverage --estimator rate,residual --n 640 --reps 20 --out cov2 --threads 2 > /dev/null 2>&1
check "check coverage: the same files for 1 and 2 threads" 'cmp -s cov1/coverage.csv cov2/coverage.csv && cmp -s cov1/manifest.json cov2/manifest.json'
"$bin" check coverage --estimator capacity --n 1000000 --reps 2 --out cov3 > cov3.txt 2> err.txt; rc=$?
check "check coverage: a size beyond every case exits 2" '[ $rc -eq 2 ] && grep -q -- "--n 1000000" err.txt && [ ! -e cov3 ]'
bad "check coverage: unknown estimator" "--estimator" check coverage --estimator mixin --out badrun
"$bin" check coverage --list --estimator rate --out covlist > list.txt 2> err.txt; rc=$?
check "check coverage --list: the rate cases, tab-separated, and no folder" '[ $rc -eq 0 ] && [ ! -s err.txt ] && [ ! -e covlist ] && grep -q "^rate	mean of n normals	640	" list.txt && [ $(wc -l < list.txt) -eq 2 ]'
bad "check coverage: reps out of range" "--reps" check coverage --estimator rate --reps 0 --out badrun
bad "check coverage: unknown intervals" "--intervals" check coverage --estimator rate --intervals bca --out badrun
bad "check coverage: unknown case" "--case" check coverage --estimator rate --case nothing --n 1000 --reps 2 --out badrun
bad "check mixing: unknown interval" "--interval" check mixing --input "$src/tests/golden/ar1.csv" --interval bca --out badrun
bad "check concentrability: bootstrap out of range" "--bootstrap" check concentrability --bootstrap -1 --out badrun

# --- apibrm check concentrability
"$bin" check concentrability "$src/experiments/configs/checks/inverted_pendulum_rate.toml" --policy greedy --m-max 3 --trajectories 500 --nu-samples 2000 --bins 1,4 --out conc1 > conc.txt 2> err.txt; rc=$?
check "check concentrability exits 0" '[ $rc -eq 0 ] && [ ! -s err.txt ]'
check "check concentrability: (m_max + 1) x bins rows" '[ $(wc -l < conc1/concentrability.csv) -eq 9 ] && head -1 conc1/concentrability.csv | grep -q "^m,bins,cells,c_hat,c_low,c_high,uncovered_mass,mass$"'
check "check concentrability: a result line" 'grep -q "^  result: sum_m gamma^m c_hat" conc.txt'
"$bin" check concentrability "$src/experiments/configs/checks/inverted_pendulum_rate.toml" --policy greedy --m-max 3 --trajectories 500 --nu-samples 2000 --bins 1,4 --out conc2 > /dev/null
check "check concentrability: same seed, same file" 'cmp -s conc1/concentrability.csv conc2/concentrability.csv'
bad "check concentrability: unknown policy" "--policy" check concentrability --policy optimal --out badrun
bad "check concentrability: bins 0" "--bins" check concentrability --bins 0,4 --out badrun

# --- apibrm check claims: the ledger, and docs/CLAIMS.md is its current output
(cd "$src" && "$bin" check claims --out "$work/claims1") > claims.txt 2> err.txt; rc=$?
check "check claims exits 0" '[ $rc -eq 0 ] && [ ! -s err.txt ]'
check "check claims: 24 claims with a verdict each" '[ $(wc -l < claims1/claims.csv) -eq 25 ] && [ $(grep -cE "^  \[(holds|fails|not checkable|undecided|holds for \|S\| only)\] " claims.txt) -eq 24 ]'
check "check claims: claims_by_reading.csv has a row per Chapter 5 claim and reading" '[ $(wc -l < claims1/claims_by_reading.csv) -gt 10 ] && grep -q "^§5.6 balancing,.*,reference,," claims1/claims_by_reading.csv'
check "check claims: docs/CLAIMS.md is up to date (regenerate: apibrm check claims, copy claims.md)" 'cmp -s claims1/claims.md "$src/docs/CLAIMS.md"'
"$bin" check claims --recorded nowhere --out claims2 > claims2.txt 2> err.txt
check "check claims without recorded studies: Chapter 5 not checkable" '[ $(grep -c "^  \[not checkable\] §[56]" claims2.txt) -eq 15 ]'
bad "check claims: positional argument" "unexpected" check claims extra --out badrun

# --- apibrm simulate
"$bin" simulate cart_pole --state 0.01,0,0,0 --actions 1,0,1,1 --seed 5 > sim1.csv 2> err.txt; rc=$?
check "simulate exits 0" '[ $rc -eq 0 ]'
check "simulate header" '[ "$(head -1 sim1.csv)" = "step,theta,theta_dot,x,x_dot,action,reward,terminal" ]'
check "simulate: one row per step plus the final state" '[ $(wc -l < sim1.csv) -eq 6 ]'
"$bin" simulate cart_pole --state 0.01,0,0,0 --actions 1,0,1,1 --seed 5 > sim2.csv
check "simulate: same seed, same trajectory" 'cmp -s sim1.csv sim2.csv'
"$bin" simulate cart_pole --state 0.01,0,0,0 --actions 1,0,1,1 --seed 6 > sim3.csv
check "simulate: noise depends on the seed" '! cmp -s sim1.csv sim3.csv'
"$bin" simulate cart_pole --state 0.01,0,0,0 --actions 1,0,1,1 --seed 6 --set noise=0 > sim4.csv
"$bin" simulate cart_pole --state 0.01,0,0,0 --actions 1,0,1,1 --seed 7 --set domain.noise=0 > sim5.csv
check "simulate: noise=0 is deterministic" 'cmp -s sim4.csv sim5.csv'
check "simulate: car falls off the left (reward -1, terminal)" '"$bin" simulate car_on_hill --state -0.95,-2 --actions 0,0,0 | grep -q ",0,-1,1$"'
bad "simulate unknown domain" "domain.name" simulate bicycle_mars --state 0 --actions 0
bad "simulate wrong state size" "--state" simulate inverted_pendulum --state 0.1 --actions 0
bad "simulate bad action" "--actions" simulate inverted_pendulum --state 0.1,0 --actions 0,7
bad "simulate unknown parameter" "domain.colour" simulate inverted_pendulum --state 0.1,0 --actions 0 --set colour=1
bad "simulate NaN state" "--state" simulate inverted_pendulum --state nan,0 --actions 0

# --- apibrm svr
printf '1.5 1:0.1 2:0.2\n0.5 1:0.4 2:0.1\n-0.3 1:0.9 2:0.7\n2.0 1:0.3 2:0.8\n' > train.txt
"$bin" svr train.txt -s 3 -t 2 -c 10 -p 0.01 -g 0.5 --model train.model > svr.txt 2> err.txt; rc=$?
check "svr exits 0" '[ $rc -eq 0 ]'
check "svr prints LIBSVM summary" 'grep -q "^obj = " svr.txt && grep -q "rho = " svr.txt && grep -q "^nSV = " svr.txt && grep -q "kkt_violation" svr.txt'
check "svr writes a model" 'grep -q "^svm_type epsilon_svr" train.model && grep -q "^kernel_type rbf" train.model'
if command -v svm-predict > /dev/null; then
  check "svm-predict reads our model" 'svm-predict train.txt train.model pred.txt > /dev/null && [ $(wc -l < pred.txt) -eq 4 ]'
fi
# the primal finite-Newton solver (§3.13): Δ → ε meets SMO's objective; Δ = inf is kernel ridge regression
"$bin" svr train.txt -c 10 -p 0.01 -g 0.5 --primal --delta 0.010001 --model primal.model > primal.txt 2> err.txt; rc=$?
check "svr --primal exits 0" '[ $rc -eq 0 ] && grep -q "^primal: delta = 0.010001" primal.txt && grep -q "status = converged" primal.txt'
obj_of() { awk '/^obj = /{sub(",", "", $3); print $3}' "$1"; }
check "svr --primal: obj meets SMO's as Delta -> eps" 'awk -v a="$(obj_of svr.txt)" -v b="$(obj_of primal.txt)" "BEGIN { d = a - b; exit !(d * d < 1e-6 * a * a) }"'
check "svr --primal --delta inf converges" '"$bin" svr train.txt -p 0 --primal --delta inf --model ridge.model | grep -q "status = converged"'
if command -v svm-predict > /dev/null; then
  check "svm-predict reads the primal model" 'svm-predict train.txt primal.model pred2.txt > /dev/null && [ $(wc -l < pred2.txt) -eq 4 ]'
fi
bad "svr --delta <= eps" "--delta" svr train.txt -p 0.1 --primal --delta 0.05 --model badrun
bad "svr --delta without --primal" "--delta" svr train.txt --delta 0.5 --model badrun
printf '1 1:0.5\n2 1:oops\n' > badsvr.txt
bad "svr malformed line" "badsvr.txt:2" svr badsvr.txt --model badrun
check "svr malformed: no model" '[ ! -e badsvr.txt.model ]'
bad "svr missing file" "missing.txt" svr missing.txt
bad "svr C <= 0" "-c" svr train.txt -c 0 --model badrun
bad "svr bad kernel" "-t 1" svr train.txt -t 1 --model badrun

# --- a NaN where it starts (core/mdp/domain.h's test hook): exit 1 naming the step, nothing written
nan() {  # name, expected text, args...
  local name=$1 text=$2; shift 2
  rm -rf nanrun; APIBRM_TEST_NAN_AT_STEP=${NAN_STEP:-57} "$bin" "$@" --out nanrun > /dev/null 2> err.txt; local rc=$?
  check "$name: exit 1" '[ $rc -eq 1 ]'
  check "$name: one line naming '$text' and the NaN" '[ $(wc -l < err.txt) -eq 1 ] && grep -qF -- "$text" err.txt && grep -q "numerical failure: .*next state (nan" err.txt'
  check "$name: no run folder" '[ ! -e nanrun ] && [ -z "$(ls -A | grep tmp-)" ]'
}
nan "NaN in an online step" "online step 57 (sample" run "$src/experiments/configs/inverted_pendulum_online.toml" --set online.steps=200
nan "NaN in offline sampling" "sampling: transition 57" run
NAN_STEP=300 nan "NaN in an evaluation episode" "evaluation episode step" run "$src/experiments/configs/inverted_pendulum_online.toml" --set online.steps=200 --set evaluation.runs=1
nan "NaN in a baseline's online step" "online step 57" run "$src/experiments/configs/inverted_pendulum_online.toml" --set experiment.algorithm=q_learning --set online.steps=200

# NaN in every reader's input: the documented exit 2 naming the file and line (or the flag).
printf 'x\n0.1\nnan\n0.3\n' > nan_path.csv
bad "NaN in a check-mixing path" "nan_path.csv:3" check mixing --input nan_path.csv --out badrun
printf '1 1:0.5\n2 1:nan\n' > nan_libsvm.txt
bad "NaN in a LIBSVM file" "nan_libsvm.txt:2" svr nan_libsvm.txt
bad "NaN in a simulate state" "--state nan,0" simulate inverted_pendulum --state nan,0 --actions 0
"$bin" run --out nan_src > /dev/null && head -2 nan_src/transitions.csv > nan_transitions.csv && echo "1,0,nan,2,0" >> nan_transitions.csv
bad "NaN in a transitions.csv" "nan_transitions.csv:3" run --set 'sampling.transitions="nan_transitions.csv"' --out badrun

if [ $fail -ne 0 ]; then echo "cli_test: FAILED"; exit 1; fi
echo "cli_test: all checks passed"
