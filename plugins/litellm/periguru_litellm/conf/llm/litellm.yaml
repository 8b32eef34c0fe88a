# Any model litellm knows; the key is read from the provider's variable (OPENAI_API_KEY, ...).
name: litellm
model: gpt-4o
api_base: ""
api_key_env: ""
mode: tools          # tools: function calling; text: the call is read from the reply text
use_image: true      # send the screenshot when the prompt carries one (agent.use_image=true)
image_max_side: 1280
image_detail: auto
temperature: 0.0
max_tokens: 512
timeout_s: 60.0
retries: 3
backoff_s: 2.0
max_backoff_s: 30.0
input_cost_per_token: 0.0   # 0: litellm's bundled price list
output_cost_per_token: 0.0
extra: {}
