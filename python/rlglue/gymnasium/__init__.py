"""Where the RL-Glue world meets the Gymnasium world (needs gymnasium and numpy; the rest of
rlglue does not):

* `python -m rlglue.gymnasium serve ENV_ID [--host H] [--port P] [key=value ...]` serves any
  registered Gymnasium environment as an RL-Glue environment (rlglue.gymnasium.served);
* `RLGlueEnv(host, port)` is a Gymnasium environment whose dynamics are any RL-Glue environment
  program (rlglue.gymnasium.env);
* rlglue.gymnasium.spaces maps spaces to task specs and back.
"""

from rlglue.gymnasium.env import RLGlueEnv
from rlglue.gymnasium.served import EnvironmentRaised, GymnasiumEnvironment, serve
from rlglue.gymnasium.spaces import UnsupportedSpace, spaces_from_task_spec

__all__ = ["RLGlueEnv", "GymnasiumEnvironment", "EnvironmentRaised", "serve",
           "UnsupportedSpace", "spaces_from_task_spec"]
