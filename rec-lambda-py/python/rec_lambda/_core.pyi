"""Type stubs of rec_lambda._core, the compiled half of rec_lambda."""

from typing import Any, Callable, Dict, List, Mapping, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

__version__: str
POLICIES: List[str]
CONTROLS: List[str]
TASKS: List[str]
EXPERIMENT_TASKS: List[str]

class Agent:
    """A tabular Q(λ) agent (replacing traces, Watkins' cut) with a policy and an exploration control."""

    def __init__(
        self,
        n_states: int,
        n_actions: int,
        *,
        alpha: float,
        gamma: float,
        lambda_: float,
        policy: str = "egreedy",
        control: str = "fixed",
        value: Optional[float] = None,
        boltzmann_temperature: Optional[float] = None,
        trace_threshold: Optional[float] = None,
        zero_other_traces: Optional[bool] = None,
        q_init: Optional[float] = None,
        rec: Optional[Mapping[str, Any]] = None,
        meta: Optional[Mapping[str, Mapping[str, Any]]] = None,
        seed: int = 0,
    ) -> None: ...
    def act(self, state: int) -> int:
        """Draws this step's exploration parameter and returns the policy's action in ``state``."""
    def learn(
        self, state: int, action: int, reward: float, next_state: int, terminated: bool, truncated: bool = False
    ) -> None:
        """The Q(λ) update for the transition from the state ``act`` was called with."""
    def begin_episode(self) -> None:
        """Starts an episode: clears the traces; REC-global draws its θ."""
    def end_episode(self, episode_return: float) -> None:
        """Ends an episode with its undiscounted return (REC-global learns from it)."""
    def train(
        self,
        env: Any,
        episodes: Optional[int] = None,
        steps: Optional[int] = None,
        max_episode_steps: Optional[int] = None,
        seed: Optional[int] = None,
    ) -> npt.NDArray[np.float64]:
        """Learns on a Gymnasium env or a Task; one return per episode (a reward per step on a continuing Task)."""
    def greedy_policy(self) -> npt.NDArray[np.int64]:
        """The greedy action of every state (lowest index among ties)."""
    def reseed(self, seed: int) -> None:
        """Re-seeds the agent's generator; the values are kept."""
    @property
    def q(self) -> npt.NDArray[np.float64]:
        """Q(s, a), shape (n_states, n_actions), a copy."""
    @property
    def mu(self) -> Union[npt.NDArray[np.float64], float, None]:
        """REC's μ (θ space): per state under rec-local, a float under rec-global, None under fixed."""
    @property
    def sigma(self) -> Union[npt.NDArray[np.float64], float, None]:
        """REC's σ, shaped as ``mu``."""
    @property
    def epsilon(self) -> Optional[npt.NDArray[np.float64]]:
        """VDBE-Softmax's per-state ε(s); None for other policies."""
    @property
    def step_parameters(self) -> Optional[Tuple[float, float, float]]:
        """(exploration, λ, α) of the step ``act`` began, until ``learn``."""
    @property
    def episode_lengths(self) -> npt.NDArray[np.uint64]:
        """Episode lengths of the last ``train``."""
    @property
    def episode_goals(self) -> npt.NDArray[np.int64]:
        """Goal index each episode of the last ``train`` ended at; −1 at the step limit."""
    @property
    def n_states(self) -> int: ...
    @property
    def n_actions(self) -> int: ...
    @property
    def policy(self) -> str: ...
    @property
    def control(self) -> str: ...
    @property
    def alpha(self) -> float: ...
    @property
    def gamma(self) -> float: ...
    @property
    def lambda_(self) -> float: ...
    @property
    def seed(self) -> int: ...

class Task:
    """A built-in task (crawler, mountain-car, two-goal-mountain-car, frozen-lake, cliff-walking, taxi) as a Rust environment."""

    def __init__(self, kind: str, *, seed: int = 0, time_limit: bool = True, **settings: Any) -> None: ...
    def reset(self, seed: Optional[int] = None) -> int:
        """Starts an episode and returns the start state; ``seed`` re-seeds the task's generator first."""
    def step(self, action: int) -> Tuple[int, float, bool, bool]:
        """Takes ``action``: (state, reward, terminated, truncated)."""
    @property
    def state(self) -> int: ...
    @property
    def observation(self) -> Optional[npt.NDArray[np.float64]]:
        """A mountain car's (position, velocity); None for the crawler."""
    @property
    def observation_bounds(self) -> Optional[Tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]]: ...
    @property
    def goal(self) -> Optional[str]:
        """The goal the last step reached, if terminal."""
    @property
    def n_states(self) -> int: ...
    @property
    def n_actions(self) -> int: ...
    @property
    def kind(self) -> str: ...
    @property
    def episodic(self) -> bool: ...
    @property
    def max_episode_steps(self) -> Optional[int]: ...
    @property
    def goal_names(self) -> List[str]: ...
    @property
    def bins(self) -> Optional[List[int]]: ...

def run_experiment(
    config: Union[str, Dict[str, Any]],
    out: str,
    *,
    origin: Optional[str] = None,
    overrides: Sequence[Union[str, Tuple[str, Any]]] = ...,
    runs: Optional[int] = None,
    seed: Optional[int] = None,
    threads: Optional[int] = None,
    shard: Union[str, Tuple[int, int], None] = None,
    force: bool = False,
    max_memory: Union[int, str, None] = None,
    progress: Optional[Callable[[str, int], None]] = None,
) -> Dict[str, Any]:
    """The CLI's sweep driver: runs an experiment (TOML text or dict) into ``out``; returns what it did."""

def keys() -> str:
    """The configuration reference as Markdown."""
