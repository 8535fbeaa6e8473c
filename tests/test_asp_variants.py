"""Variants and rule folders (marco_asp/solving/rules.py, asp/variants.yaml), and the
must-show ablation: instructions that need an implicit Turn or an implicit Travel
succeed with the full variant and change as expected without the inferring modules.

The comb map (tests/asp_maps.py):

    A ---- B ---- L ---- Z ---- o ---- F        blue A..Z, brick Z..F
           |    (lamp) (easel)       (sofa)
           G             H (chair)              wood side halls south
"""

from __future__ import annotations

import shutil

import pytest

from asp_facts import STRICT, one_step
from asp_maps import CX, MA, MB, MG, ML, MZ, comb, cross
from marco_asp import ASP_DIR
from marco_asp.errors import MarcoError
from marco_asp.solving.planner import Planner
from marco_asp.solving.rules import load_variants, module_files
from marco_asp.world.simulator import Pose

FULL = [
    "defined",
    "world",
    "perception",
    "routes",
    "views",
    "shapes",
    "fuzzy",
    "regions",
    "generic",
    "steps",
    "cas_turn",
    "cas_travel",
    "cas_conditions",
    "verify",
    "infer_turn",
    "infer_travel",
    "explore",
    "find",
    "find_goal",
    "winding",
    "recover",
    "prefer",
    "show",
]


def stems(files) -> list[str]:
    return [f.stem for f in files]


# -- shipped variants ----------------------------------------------------------------------


@pytest.mark.parametrize(
    "variant, dropped",
    [
        ("full", []),
        ("no_implicit_travel", ["infer_travel", "find", "find_goal"]),
        ("no_implicit_turn", ["infer_turn"]),
        ("explicit_only", ["infer_travel", "infer_turn", "explore", "find", "find_goal"]),
        ("no_find_goal", ["find_goal"]),
        ("no_regions", ["regions"]),
    ],
)
def test_module_files_of_each_shipped_variant(variant, dropped):
    files = module_files(variant)
    assert stems(files) == [m for m in FULL if m not in dropped]
    assert all(f.parent == ASP_DIR and f.is_file() for f in files)


def test_the_shipped_variants_are_exactly_these():
    assert set(load_variants()) == {
        "full",
        "no_implicit_travel",
        "no_implicit_turn",
        "explicit_only",
        "no_find_goal",
        "no_regions",
    }


def test_without_drops_a_module():
    assert stems(module_files("full", ("explore", "recover"))) == [
        m for m in FULL if m not in ("explore", "recover")
    ]


def test_without_an_unknown_module_is_an_error():
    with pytest.raises(MarcoError, match="--without telepathy: no such module"):
        module_files("full", ("telepathy",))
    with pytest.raises(MarcoError, match="telepathy"):
        Planner(comb(), without=("telepathy",))


def test_unknown_variant_is_an_error():
    with pytest.raises(MarcoError, match="unknown variant 'fullest'"):
        module_files("fullest")


def test_rules_that_are_not_a_folder(tmp_path):
    with pytest.raises(MarcoError, match="no such folder"):
        module_files("full", rules_dir=tmp_path / "missing")
    (tmp_path / "file.lp").write_text("a.\n", encoding="utf-8")
    with pytest.raises(MarcoError, match="a file, not a folder"):
        module_files("full", rules_dir=tmp_path / "file.lp")


# -- a rules folder ----------------------------------------------------------------------------

TURN_LEFT = one_step("turn", "direction(K,left).")


def test_a_module_in_the_rules_folder_replaces_the_shipped_one(tmp_path):
    # an edited cas_turn.lp that mirrors the directions: "left" turns right
    text = (ASP_DIR / "cas_turn.lp").read_text(encoding="utf-8")
    rule = "offer_main(K,P,H,P,H2,explicit) :- step(K,turn), direction(K,D), main_begin(K,P,H), rotate(H,D,H2)."
    assert rule in text, "cas_turn.lp changed: update this test's edit"
    edited = text.replace(
        rule,
        rule.replace("rotate(H,D,H2)", "mirror(D,D2), rotate(H,D2,H2)")
        + "\nmirror(left,right). mirror(right,left). mirror(around,around).",
    )
    (tmp_path / "cas_turn.lp").write_text(edited, encoding="utf-8")

    files = module_files("full", rules_dir=tmp_path)
    assert tmp_path / "cas_turn.lp" in files
    assert ASP_DIR / "cas_turn.lp" not in files
    assert stems(files) == FULL  # same modules, same order

    start = Pose(CX, 0)
    assert Planner(cross(), without=STRICT).solve(TURN_LEFT, start).final == Pose(CX, 270)
    assert Planner(cross(), without=STRICT, rules_dir=tmp_path).solve(
        TURN_LEFT, start
    ).final == Pose(CX, 90)


def test_a_new_module_in_the_rules_folder_is_added_where_its_variants_file_says(tmp_path):
    # a new module forbidding to end facing west: the left turn from 0 is then skipped
    (tmp_path / "never_west.lp").write_text(":- final(_,270).\n", encoding="utf-8")
    # the user's full extends the shipped full (a base naming its own name)
    (tmp_path / "variants.yaml").write_text(
        "full:\n  base: full\n  add: [never_west]\n", encoding="utf-8"
    )
    files = module_files("full", rules_dir=tmp_path)
    assert stems(files) == FULL + ["never_west"]
    # the shipped variants derived from full see the user's full
    assert stems(module_files("explicit_only", rules_dir=tmp_path))[-1] == "never_west"
    plan = Planner(cross(), without=STRICT, rules_dir=tmp_path).solve(TURN_LEFT, Pose(CX, 0))
    assert plan.final == Pose(CX, 0) and plan.steps[0].skipped


def test_a_new_module_can_be_left_out_again(tmp_path):
    (tmp_path / "never_west.lp").write_text(":- final(_,270).\n", encoding="utf-8")
    (tmp_path / "variants.yaml").write_text(
        "full:\n  base: full\n  add: [never_west]\n", encoding="utf-8"
    )
    assert stems(module_files("full", ("never_west",), rules_dir=tmp_path)) == FULL


def test_a_file_naming_no_module_is_one_error_naming_the_nearest(tmp_path):
    # "fuzy.lp" is a misspelt fuzzy.lp, not a new module
    (tmp_path / "fuzy.lp").write_text((ASP_DIR / "fuzzy.lp").read_text(), encoding="utf-8")
    with pytest.raises(MarcoError) as err:
        module_files("full", rules_dir=tmp_path)
    message = str(err.value)
    assert "\n" not in message
    assert "fuzy.lp: matches no rule module" in message and "did you mean fuzzy.lp?" in message


def test_user_modules_say_what_came_from_the_rules_folder(tmp_path):
    from marco_asp.followers.config import module_records
    from marco_asp.solving.rules import user_modules

    shutil.copy(ASP_DIR / "prefer.lp", tmp_path / "prefer.lp")
    files = module_files("full", rules_dir=tmp_path)
    assert [(f.name, what) for f, what in user_modules(files, tmp_path)] == [
        ("prefer.lp", "replaces the shipped module")
    ]
    records = {r["module"]: r for r in module_records(files, tmp_path)}
    assert records["prefer"]["from"] == "rules folder" and records["steps"]["from"] == "shipped"
    assert len(records["steps"]["sha256"]) == 64


def test_an_unsafe_variable_names_the_file_line_and_variable(tmp_path):
    text = (ASP_DIR / "fuzzy.lp").read_text(encoding="utf-8")
    line = text.count("\n") + 1
    (tmp_path / "fuzzy.lp").write_text(text + "odd(X) :- not seat(X).\n", encoding="utf-8")
    with pytest.raises(MarcoError) as err:
        Planner(cross(), rules_dir=tmp_path).solve(TURN_LEFT, Pose(CX, 0))
    message = str(err.value)
    assert f"{tmp_path / 'fuzzy.lp'}:{line}:" in message
    assert "unsafe variables" in message and "'X' is unsafe" in message
    assert "<block>" not in message and "#inc_base" not in message


def test_clingo_options_pass_through():
    assert Planner(cross(), clingo_args=["--seed=3"]).solve(TURN_LEFT, Pose(CX, 0)).ok
    with pytest.raises(MarcoError, match="clingo"):
        Planner(cross(), clingo_args=["--no-such-option"]).solve(TURN_LEFT, Pose(CX, 0))


def test_a_copied_static_module_is_used_too(tmp_path):
    # perception is grounded once per map: an edited copy must still take effect.
    # Here the edit blinds the follower to objects, so "walk to the easel" fails.
    text = (ASP_DIR / "perception.lp").read_text(encoding="utf-8")
    assert "objsee(P,O) :- object(P,O)." in text
    (tmp_path / "perception.lp").write_text(
        text.replace("objsee(P,O) :- object(P,O).", "objsee(P,O) :- object(P,O), #false."),
        encoding="utf-8",
    )
    facts = one_step("travel", "until(K,v(1,1,1)).", {1: "sees(V,obj(easel),here)."})
    assert Planner(comb(), without=STRICT).solve(facts, Pose(MA, 90)).final == Pose(MZ, 90)
    assert (
        Planner(comb(), without=STRICT, rules_dir=tmp_path)
        .solve(facts, Pose(MA, 90))
        .steps[0]
        .relaxed
    )


def test_a_variants_file_in_the_rules_folder(tmp_path):
    (tmp_path / "variants.yaml").write_text(
        "strict:\n  base: full\n  without: [recover]\n"
        "west_free:\n  base: explicit_only\n  add: [never_west]\n",
        encoding="utf-8",
    )
    (tmp_path / "never_west.lp").write_text(":- final(_,270).\n", encoding="utf-8")
    variants = load_variants(tmp_path)
    assert {"full", "strict", "west_free"} <= set(variants)
    assert stems(module_files("strict", rules_dir=tmp_path)) == [m for m in FULL if m != "recover"]
    # a module named by a variant is not added to the others
    assert "never_west" not in stems(module_files("full", rules_dir=tmp_path))
    assert stems(module_files("west_free", rules_dir=tmp_path))[-1] == "never_west"

    impossible = one_step("turn", "until(K,v(1,1,1)).", {1: "sees(V,obj(barstool),front)."})
    assert (
        Planner(comb(), without=STRICT, variant="strict", rules_dir=tmp_path)
        .solve(impossible, Pose(MA, 90))
        .status
        == "no plan"
    )
    assert (
        Planner(cross(), without=STRICT, variant="west_free", rules_dir=tmp_path)
        .solve(TURN_LEFT, Pose(CX, 0))
        .steps[0]
        .skipped
    )


def test_a_broken_variants_file_is_one_clear_error(tmp_path):
    (tmp_path / "variants.yaml").write_text("strict: [unclosed\n", encoding="utf-8")
    with pytest.raises(MarcoError, match="variants.yaml: line .*YAML syntax error"):
        module_files("full", rules_dir=tmp_path)


def test_a_variant_naming_a_missing_module(tmp_path):
    (tmp_path / "variants.yaml").write_text("odd:\n  base: full\n  add: [ghost]\n")
    with pytest.raises(MarcoError, match="module 'ghost' not found"):
        module_files("odd", rules_dir=tmp_path)


def test_a_module_with_a_syntax_error_names_its_file(tmp_path):
    shutil.copy(ASP_DIR / "prefer.lp", tmp_path / "prefer.lp")
    (tmp_path / "prefer.lp").write_text("#minimize { 1 : step(K,_) \n", encoding="utf-8")
    with pytest.raises(MarcoError, match="prefer.lp"):
        Planner(comb(), without=STRICT, rules_dir=tmp_path).solve(TURN_LEFT, Pose(MA, 90))


# -- the must-show: implicit actions and the ablation variants ------------------------------------

# B facing east, "go down the wood hall": the wood hall leaves B southwards (needs a Turn)
NEEDS_TURN = (
    one_step("travel", "path(K,v(1,1,1)).", {1: "sees(V,floor(wood),front)."}),
    Pose(MB, 90),
)
# A facing east, "at the easel, turn right": the easel is three places on (needs a Travel)
NEEDS_TRAVEL = (
    one_step("turn", "direction(K,right). pre(K,v(1,1,1)).", {1: "sees(V,obj(easel),here)."}),
    Pose(MA, 90),
)

RIGHT_TURN_POSE = Pose(MG, 180)  # down the wood hall at G
RIGHT_TRAVEL_POSE = Pose(MZ, 180)  # at the easel, facing the chair's hall
NO_TURN_POSE = Pose(ML, 90)  # went straight on east: the wood path is not followed
NO_TRAVEL_POSE = Pose(MA, 180)  # turned right on the spot, facing A's south wall


@pytest.mark.parametrize(
    "variant, turn_case, travel_case",
    [
        ("full", (RIGHT_TURN_POSE, "implicit_turn"), (RIGHT_TRAVEL_POSE, "implicit_travel")),
        ("no_implicit_turn", (NO_TURN_POSE, None), (RIGHT_TRAVEL_POSE, "implicit_travel")),
        ("no_implicit_travel", (RIGHT_TURN_POSE, "implicit_turn"), (NO_TRAVEL_POSE, None)),
        ("explicit_only", (NO_TURN_POSE, None), (NO_TRAVEL_POSE, None)),
    ],
)
def test_implicit_actions_by_variant(variant, turn_case, travel_case):
    planner = Planner(comb(), without=STRICT, variant=variant)
    for (facts, start), (pose, inferred) in ((NEEDS_TURN, turn_case), (NEEDS_TRAVEL, travel_case)):
        plan = planner.solve(facts, start)
        assert plan.ok
        assert plan.final == pose, f"{variant}: {facts.strip()}"
        assert plan.steps[0].inferred == inferred
        # what the ablated plan could not honour is reported, not hidden
        if pose in (NO_TURN_POSE,):
            assert "path" in plan.steps[0].unmet
        if pose in (NO_TRAVEL_POSE,):
            assert plan.steps[0].unmet == ["pre"]


def test_without_flags_match_the_named_variants():
    for without, variant in (
        (("infer_turn",), "no_implicit_turn"),
        (("infer_travel", "find", "find_goal"), "no_implicit_travel"),
        (("find_goal",), "no_find_goal"),
        (("regions",), "no_regions"),
    ):
        assert module_files("full", without) == module_files(variant)
