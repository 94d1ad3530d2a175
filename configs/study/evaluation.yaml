# The study's report set on 20 fresh evaluation environments (environments/evaluation/, generated
# for the study with seeds 1001-1020 and never used for tuning): the chosen readings
# (configs/methods/), 20 trials, 3000 steps (scripts/study, docs/fidelity.md).
name: study-evaluation
seed: 2028
steps: 3000
trials: 20
environments: [../../environments/evaluation/eval01.yaml, ../../environments/evaluation/eval02.yaml, ../../environments/evaluation/eval03.yaml, ../../environments/evaluation/eval04.yaml, ../../environments/evaluation/eval05.yaml, ../../environments/evaluation/eval06.yaml, ../../environments/evaluation/eval07.yaml, ../../environments/evaluation/eval08.yaml, ../../environments/evaluation/eval09.yaml, ../../environments/evaluation/eval10.yaml, ../../environments/evaluation/eval11.yaml, ../../environments/evaluation/eval12.yaml, ../../environments/evaluation/eval13.yaml, ../../environments/evaluation/eval14.yaml, ../../environments/evaluation/eval15.yaml, ../../environments/evaluation/eval16.yaml, ../../environments/evaluation/eval17.yaml, ../../environments/evaluation/eval18.yaml, ../../environments/evaluation/eval19.yaml, ../../environments/evaluation/eval20.yaml]
methods: [../methods/fp-aw.yaml, ../methods/fp.yaml, ../methods/fs.yaml, ../methods/af.yaml]
true_costs: [protection, obstacle, violation]
output: ../../results/study/evaluation
