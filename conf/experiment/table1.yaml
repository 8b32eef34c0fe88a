# @package _global_
# The paper's Table I: AppAgent's grid vs element labels vs the HTML-like document, with and
# without the screenshot. Pick the backend on the command line: +llm=oracle, +llm=heuristic,
# +llm=local, +llm=gpt-4o, +llm=gpt-4-vision-preview.
bench:
  name: table1
hydra:
  mode: MULTIRUN
  sweeper:
    params:
      formatter.name: grid,labels,document
      agent.use_image: true,false
