# Reruns a benchmark from the reply cache: no model is called; a prompt never seen is an error.
# Empty cache_dir: $PERIGURU_REPLY_CACHE, else ~/.cache/periguru/replies. Empty backend/model: the
# only backend/model recorded in that folder.
defaults:
  - /schema/llm/replay@_here_
  - _self_

cache_dir: ${oc.select:llm_cache.dir,""}   # the folder the recording run wrote to, when the config names one
