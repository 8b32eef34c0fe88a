# The paper's multimodal model (needs OPENAI_API_KEY; OpenAI has retired it, so prefer gpt-4o).
# litellm's price list no longer has it: its last published prices, $10 / $30 per million tokens.
defaults:
  - litellm
  - _self_
model: gpt-4-vision-preview
mode: text
image_detail: high
input_cost_per_token: 1.0e-05
output_cost_per_token: 3.0e-05
