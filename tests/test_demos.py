"""Demonstrations: validation, recording against Gymnasium's own dynamics, files, demonstrators."""

import json
import zipfile

import gymnasium
import numpy as np
import pytest

from rlfd_teach.demos import ArchiveError, Demonstration, RandomPolicy, episode_lengths, hand_coded_cartpole, record
from rlfd_teach.demos.demonstration import FILE_FORMAT, FORMAT_VERSION
from rlfd_teach.demos.storage import write_archive
from rlfd_teach.domains.cartpole import CARTPOLE


def make_cartpole():
    return gymnasium.make("CartPole-v1", sutton_barto_reward=True, max_episode_steps=500)


def always(action):
    return lambda observation: action


def small_demo(**overrides):
    fields = dict(states=[[0.0, 1.0], [2.0, 3.0], [4.0, 5.0]], actions=[0, 1, 1], n_actions=2,
                  episode_starts=[0, 2], domain="toy", demonstrator="test", seed=7, random_move_prob=0.05)
    return Demonstration(**{**fields, **overrides})


# --- Demonstration -------------------------------------------------------------------------------------------


def test_demonstration_holds_read_only_copies_of_its_arrays():
    states = np.array([[0.0, 1.0], [2.0, 3.0], [4.0, 5.0]])
    demo = small_demo(states=states)
    states[0, 0] = 99.0
    assert demo.states[0, 0] == 0.0
    with pytest.raises(ValueError):
        demo.states[0, 0] = 1.0
    assert demo.states.dtype == np.float64 and demo.actions.dtype == np.int64
    assert (len(demo), demo.n_dims, demo.n_episodes) == (3, 2, 2)
    assert [demo.actions[part].tolist() for part in demo.episodes()] == [[0, 1], [1]]


@pytest.mark.parametrize(
    "overrides, error, words",
    [
        (dict(states=[[0.0, 1.0], [2.0, 3.0]]), ValueError, ["actions", "shape (2,)"]),
        (dict(states=[0.0, 1.0, 2.0]), ValueError, ["states", "2-dimensional"]),
        (dict(states=np.zeros((0, 2)), actions=[], episode_starts=[0]), ValueError, ["empty"]),
        (dict(states=[[0.0, np.nan], [2.0, 3.0], [4.0, 5.0]]), ValueError, ["states", "NaN"]),
        (dict(states=[[0.0, np.inf], [2.0, 3.0], [4.0, 5.0]]), ValueError, ["states", "infinite"]),
        (dict(actions=[0.0, 1.0, 1.0]), TypeError, ["actions", "integer", "float64"]),
        (dict(actions=[0, 2, 1]), ValueError, ["actions", "0 .. 1", "n_actions=2"]),
        (dict(actions=[-1, 0, 1]), ValueError, ["actions", "0 .. 1"]),
        (dict(n_actions=0), ValueError, ["n_actions"]),
        (dict(episode_starts=[1]), ValueError, ["episode_starts", "start at 0"]),
        (dict(episode_starts=[0, 2, 2]), ValueError, ["episode_starts", "strictly"]),
        (dict(episode_starts=[0, 3]), ValueError, ["episode_starts", "3 steps"]),
        (dict(seed=-1), ValueError, ["seed"]),
        (dict(random_move_prob=1.5), ValueError, ["random_move_prob", "[0, 1]"]),
        (dict(domain=3), TypeError, ["domain", "string"]),
        (dict(states=np.zeros((3, 0))), ValueError, ["states", "at least one column", "(3, 0)"]),
        (dict(actions=[True, False, True]), TypeError, ["actions", "integer", "bool"]),
        (dict(n_actions=True), TypeError, ["n_actions", "integer", "bool"]),
        (dict(n_actions=2.0), TypeError, ["n_actions", "integer", "float"]),
        (dict(seed=True), TypeError, ["seed", "integer", "bool"]),
        (dict(seed=1.5), TypeError, ["seed", "integer"]),
        (dict(random_move_prob=np.nan), ValueError, ["random_move_prob", "finite"]),
        (dict(random_move_prob=True), TypeError, ["random_move_prob", "real number"]),
        (dict(episode_starts=[0.0]), TypeError, ["episode_starts", "integer"]),
        (dict(episode_starts=[False]), TypeError, ["episode_starts", "integer"]),
        (dict(states="abc"), TypeError, ["states", "float64"]),
    ],
)
def test_bad_demonstrations_are_refused_with_a_message_naming_the_problem(overrides, error, words):
    with pytest.raises(error) as raised:
        small_demo(**overrides)
    for word in words:
        assert word in str(raised.value)


def test_equality_compares_arrays_and_metadata():
    assert small_demo() == small_demo()
    assert small_demo() != small_demo(actions=[1, 1, 1])
    assert small_demo() != small_demo(seed=8)
    assert "n_steps=3" in repr(small_demo())


# --- record -----------------------------------------------------------------------------------------------------


def test_record_keeps_exactly_n_steps_across_episode_resets():
    demo = record(make_cartpole(), RandomPolicy(2, seed=0), n_steps=300, random_move_prob=0.0, seed=1)
    assert len(demo) == 300 and demo.n_episodes > 5  # a random policy drops the pole after ~22 steps
    assert demo.metadata == {"n_actions": 2, "domain": "CartPole-v1", "demonstrator": "random", "seed": 1,
                             "random_move_prob": 0.0}


def test_recorded_pairs_are_transitions_of_gymnasium_cartpole():
    """Replaying each recorded action in Gymnasium's own env from the recorded state gives the next recorded state,
    and every episode but the last ends in a failure (or at the step cap)."""
    demo = record(make_cartpole(), RandomPolicy(2, seed=3), n_steps=400, random_move_prob=0.3, seed=2)
    env = make_cartpole()
    env.reset(seed=0)
    starts = set(demo.episode_starts.tolist())
    for i in range(len(demo) - 1):
        env.unwrapped.state = demo.states[i].copy()
        env.unwrapped.steps_beyond_terminated = None  # we teleport the cart, so the previous episode is over
        next_state, _, terminated, _, _ = env.step(int(demo.actions[i]))
        if i + 1 in starts:
            assert terminated, f"episode boundary at step {i + 1} without the pole falling"
            assert np.all(np.abs(demo.states[i + 1]) <= 0.05), "a new episode starts from Gymnasium's reset range"
        else:
            assert not terminated
            np.testing.assert_allclose(demo.states[i + 1], next_state, rtol=0, atol=1e-6)  # float32 observations


def test_random_moves_replace_the_policy_action_with_the_right_probability():
    p, n = 0.2, 6000
    demo = record(make_cartpole(), always(0), n_steps=n, random_move_prob=p, seed=4)
    # A random move is uniform over {0, 1}, so action 1 appears with probability p / 2.
    ones = demo.actions.mean()
    assert abs(ones - p / 2) < 4 * np.sqrt(p / 2 * (1 - p / 2) / n)
    assert np.all(record(make_cartpole(), always(0), n_steps=200, random_move_prob=0.0, seed=4).actions == 0)


def test_recording_is_seeded():
    first = record(make_cartpole(), hand_coded_cartpole, n_steps=200, seed=5)
    assert first == record(make_cartpole(), hand_coded_cartpole, n_steps=200, seed=5)
    assert first != record(make_cartpole(), hand_coded_cartpole, n_steps=200, seed=6)


def test_record_accepts_an_env_id_and_a_domain_object():
    from_id = record("CartPole-v1", hand_coded_cartpole, n_steps=50, seed=0)
    from_domain = record(CARTPOLE, hand_coded_cartpole, n_steps=50, seed=0)
    assert from_id.domain == "CartPole-v1" and from_domain.domain == CARTPOLE.name
    np.testing.assert_array_equal(from_id.states, from_domain.states)  # same dynamics, same seeds


def test_record_refuses_bad_arguments_and_bad_policies():
    with pytest.raises(ValueError, match="n_steps"):
        record(make_cartpole(), hand_coded_cartpole, n_steps=0, seed=0)
    with pytest.raises(ValueError, match="random_move_prob"):
        record(make_cartpole(), hand_coded_cartpole, n_steps=5, random_move_prob=-0.1, seed=0)
    with pytest.raises(ValueError, match="returned 2 at step 0"):
        record(make_cartpole(), always(2), n_steps=5, seed=0)
    with pytest.raises(ValueError, match="returned 0.5"):
        record(make_cartpole(), always(0.5), n_steps=5, seed=0)
    with pytest.raises(ValueError, match="Discrete"):
        record("Pendulum-v1", always(0), n_steps=5, seed=0)
    with pytest.raises(TypeError, match="env_or_domain"):
        record(42, hand_coded_cartpole, n_steps=5, seed=0)


class DictObservationEnv(gymnasium.Env):
    observation_space = gymnasium.spaces.Dict({"position": gymnasium.spaces.Discrete(3)})
    action_space = gymnasium.spaces.Discrete(2)

    def reset(self, *, seed=None, options=None):
        super().reset(seed=seed)
        return {"position": 0}, {}

    def step(self, action):
        return {"position": 1}, 0.0, False, False, {}


def test_record_refuses_observations_that_are_not_flat_vectors():
    with pytest.raises(TypeError, match="flat vector of numbers.*dict"):
        record(DictObservationEnv(), always(0), n_steps=3, seed=0)


# --- files ------------------------------------------------------------------------------------------------------


def test_save_load_round_trip_is_exact(tmp_path):
    demo = record(make_cartpole(), hand_coded_cartpole, n_steps=700, seed=9)
    path = tmp_path / "demo.npz"
    demo.save(path)
    loaded = Demonstration.load(path)
    assert loaded == demo
    for name in ("states", "actions", "episode_starts"):
        assert getattr(loaded, name).dtype == getattr(demo, name).dtype
        assert getattr(loaded, name).tobytes() == getattr(demo, name).tobytes()
    assert list(tmp_path.iterdir()) == [path]  # no temporary file left behind


def test_a_failed_save_leaves_the_old_file_untouched(tmp_path, monkeypatch):
    path = tmp_path / "demo.npz"
    small_demo().save(path)
    before = path.read_bytes()

    def broken_savez(file, **arrays):
        file.write(b"half")
        raise OSError("disk full")

    monkeypatch.setattr(np, "savez", broken_savez)
    with pytest.raises(OSError, match="disk full"):
        small_demo(seed=8).save(path)
    assert path.read_bytes() == before
    assert list(tmp_path.iterdir()) == [path]


def test_a_truncated_file_is_reported_with_its_name(tmp_path):
    path = tmp_path / "demo.npz"
    small_demo().save(path)
    path.write_bytes(path.read_bytes()[:-40])
    with pytest.raises(ArchiveError, match=r"demo\.npz.*truncated"):
        Demonstration.load(path)


def test_foreign_files_are_reported_with_their_name(tmp_path):
    text = tmp_path / "notes.npz"
    text.write_text("not an archive")
    with pytest.raises(ArchiveError, match=r"notes\.npz"):
        Demonstration.load(text)
    other = tmp_path / "other.npz"
    np.savez(other, weights=np.zeros(3))
    with pytest.raises(ArchiveError, match=r"other\.npz.*not a rlfd_teach\.Demonstration"):
        Demonstration.load(other)
    single = tmp_path / "single.npy"
    np.save(single, np.zeros(3))
    with pytest.raises(ArchiveError, match=r"single\.npy.*\.npy array"):
        Demonstration.load(single)
    with pytest.raises(FileNotFoundError):
        Demonstration.load(tmp_path / "missing.npz")


def test_another_format_version_or_kind_is_reported(tmp_path):
    demo = small_demo()
    arrays = {"states": demo.states, "actions": demo.actions, "episode_starts": demo.episode_starts}
    newer = tmp_path / "newer.npz"
    write_archive(newer, FILE_FORMAT, FORMAT_VERSION + 1, demo.metadata, arrays)
    with pytest.raises(ArchiveError, match=rf"newer\.npz.*version {FORMAT_VERSION + 1} \(int\).*reads integer version {FORMAT_VERSION}"):
        Demonstration.load(newer)
    weights = tmp_path / "weights.npz"
    write_archive(weights, "rlfd_teach.Weights", 1, {}, {"w": np.zeros(2)})
    with pytest.raises(ArchiveError, match=r"weights\.npz.*holds a 'rlfd_teach\.Weights'"):
        Demonstration.load(weights)
    incomplete = tmp_path / "incomplete.npz"
    write_archive(incomplete, FILE_FORMAT, FORMAT_VERSION, demo.metadata, {"states": demo.states})
    with pytest.raises(ArchiveError, match=r"incomplete\.npz.*missing the arrays \['actions', 'episode_starts'\]"):
        Demonstration.load(incomplete)


@pytest.mark.parametrize("stored, shown", [('"1"', "'1' \\(str\\)"), ("true", "true \\(bool\\)"),
                                            ("1.0", "1.0 \\(float\\)"), ("null", "null \\(NoneType\\)")])
def test_only_the_integer_version_loads_and_the_message_says_what_was_stored(tmp_path, stored, shown):
    path = tmp_path / "odd.npz"
    small_demo().save(path)
    with np.load(path) as contents:
        arrays = {name: contents[name] for name in contents.files}
    header = json.loads(str(arrays["header"]))
    text = json.dumps(header).replace(f'"version": {FORMAT_VERSION}', f'"version": {stored}')
    np.savez(path, **{**arrays, "header": np.array(text)})
    expected = shown.replace("'1'", '"1"')
    with pytest.raises(ArchiveError, match=rf"odd\.npz: stored .* version {expected}; this rlfd-teach reads integer "
                                           rf"version {FORMAT_VERSION}"):
        Demonstration.load(path)


def test_saving_into_a_missing_folder_names_the_path_given(tmp_path):
    path = tmp_path / "no such folder" / "demo.npz"
    with pytest.raises(FileNotFoundError) as raised:
        small_demo().save(path)
    assert str(path) in str(raised.value) and ".tmp" not in str(raised.value)
    assert not path.parent.exists()


def test_a_file_holding_an_invalid_demonstration_is_reported(tmp_path):
    demo = small_demo()
    path = tmp_path / "bad.npz"
    arrays = {"states": demo.states, "actions": np.array([0, 5, 1]), "episode_starts": demo.episode_starts}
    write_archive(path, FILE_FORMAT, FORMAT_VERSION, demo.metadata, arrays)
    with pytest.raises(ArchiveError, match=r"bad\.npz.*invalid demonstration.*actions"):
        Demonstration.load(path)


def test_the_file_is_an_npz_with_a_json_header(tmp_path):
    path = tmp_path / "demo.npz"
    small_demo().save(path)
    with zipfile.ZipFile(path) as archive:
        assert sorted(archive.namelist()) == ["actions.npy", "episode_starts.npy", "header.npy", "states.npy"]
    with np.load(path) as contents:
        header = json.loads(str(contents["header"]))
    assert header == {"format": FILE_FORMAT, "version": FORMAT_VERSION, "metadata": small_demo().metadata}


# --- demonstrators ----------------------------------------------------------------------------------------------


def test_hand_coded_controller_pushes_under_the_falling_pole():
    assert hand_coded_cartpole([0.0, 0.0, 0.05, 0.0]) == 1
    assert hand_coded_cartpole([0.0, 0.0, -0.05, 0.0]) == 0
    assert hand_coded_cartpole([0.0, 0.0, 0.0, 0.5]) == 1


def test_hand_coded_controller_balances_sparse_reward_cartpole_with_random_moves():
    lengths = episode_lengths(make_cartpole(), hand_coded_cartpole, n_episodes=20, random_move_prob=0.05, seed=0)
    assert lengths.mean() >= 475, lengths


def test_random_policy_drops_the_pole_after_about_22_steps():
    # The well-known baseline of CartPole: a uniformly random policy balances about 22 steps on average.
    lengths = episode_lengths(make_cartpole(), RandomPolicy(2, seed=0), n_episodes=400, seed=0)
    assert 19 <= lengths.mean() <= 25, lengths.mean()
    assert RandomPolicy(2, seed=1)(None) in (0, 1)
    with pytest.raises(ValueError, match="n_actions"):
        RandomPolicy(0, seed=0)
