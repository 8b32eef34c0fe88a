# Any model litellm knows (gpt-4o unless llm.model says otherwise); the key is read from the
# provider's variable (OPENAI_API_KEY, ...). mode: tools (function calling) or text (the call is read
# from the reply text); use_image: send the screenshot when the prompt carries one
# (agent.use_image=true); input/output_cost_per_token 0: litellm's bundled price list.
# The defaults are LitellmLlm's constructor's: `periguru +llm=litellm --cfg job` shows them.
defaults:
  - /schema/llm/litellm@_here_
