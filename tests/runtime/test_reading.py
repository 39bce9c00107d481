"""readword, readlist, readchar, readchars, question and answer, read through a project's
keyboard: lines typed in turn, the end of input, nobody to type, a process that reads, and a
recomputation that reads the same lines again without asking."""

from __future__ import annotations

import pytest

from mwturtle import LogoError, Project


class Typist:
    """Types the given lines one per request, then ends the input; notes each prompt."""

    def __init__(self, *lines: str) -> None:
        self.lines = list(lines)
        self.prompts: list[str] = []

    def __call__(self, prompt: str) -> str | None:
        self.prompts.append(prompt)
        return self.lines.pop(0) if self.lines else None


def run(source: str, *lines: str, ticks: int = 0) -> str:
    return Project(read_line=Typist(*lines)).run(source, ticks=ticks)


def failure(source: str, *lines: str) -> LogoError:
    with pytest.raises(LogoError) as caught:
        run(source, *lines)
    return caught.value


def test_readword_gives_the_line_as_one_word() -> None:
    assert run("show readword show count readword", "two  words", "  ") == "two  words\n2\n"


def test_a_typed_number_is_a_number() -> None:
    assert run("print readword + 1 print (first readlist) * 2", "41", "21 x") == "42\n42\n"


def test_readlist_reads_the_line_as_if_in_brackets() -> None:
    assert run("show readlist show readlist", " a  b [c d] 3", "") == "[a b [c d] 3]\n[]\n"


def test_characters_and_lines_read_in_turn() -> None:
    # The rest of a line readchar began is what readword reads next (UCBLogo's order).
    source = "show readchar show readchars 3 show readword show readchar show readchars 4"
    assert run(source, "xyzw", "", "ab") == "x\nyzw\n\n\n\nab\n\n"


def test_readchars_across_lines_and_at_the_end() -> None:
    assert run("show readchars 5 show readchars 9", "ab", "cdef") == "ab\ncd\nef\n\n"


@pytest.mark.parametrize("count", ["-1", "1.5", '"x', "[2]"])
def test_readchars_wants_a_count(count: str) -> None:
    error = failure(f"show readchars {count}", "abc")
    assert error.kind == "doesnt_like"


@pytest.mark.parametrize("reader", ["readword", "readlist", "readchar", "readchars 2"])
def test_at_the_end_of_input_each_reader_says_so_where_it_is(reader: str) -> None:
    error = failure(f'print "ok\nshow {reader}')
    assert error.kind == "end_of_input"
    assert (error.line, error.column) == (2, 6)
    assert error.output == "ok\n"
    assert str(error) == f"{reader.partition(' ')[0]} has nothing to read: the input has ended"


def test_the_end_of_input_can_be_caught_to_stop_a_loop() -> None:
    source = """to total
make "sum 0
catch "error [repeat 1000 [make "sum :sum + readword]]
output :sum
end
print total"""
    assert run(source, "1", "2", "3") == "6\n"


def test_without_anyone_to_type_a_read_is_an_error() -> None:
    with pytest.raises(LogoError) as caught:
        Project().run("print readword")
    assert caught.value.kind == "no_input_here"


def test_a_front_end_that_sends_no_input_is_the_same_error() -> None:
    def refuses(_prompt: str) -> str | None:
        raise NotImplementedError("no stdin")  # as IPython's StdinNotImplementedError

    with pytest.raises(LogoError) as caught:
        Project(read_line=refuses).run("question [Name?]")
    assert caught.value.kind == "no_input_here"
    assert "question can't read here" in str(caught.value)


def test_question_asks_with_its_text_and_answer_reports_the_reply() -> None:
    typist = Typist("Ann Lee", "42", "[a")
    project = Project(read_line=typist)
    source = """show answer
question [What is your name?]
show answer
question "|6 * 7?|
show answer = 42
question "again
show answer"""
    assert project.run(source) == "\n[Ann Lee]\ntrue\n[a\n"
    assert typist.prompts == ["What is your name? ", "6 * 7? ", "again "]


def test_an_empty_reply_is_the_empty_word() -> None:
    assert run('question "? show emptyp answer show wordp answer', "") == "true\ntrue\n"


def test_a_process_that_reads_holds_its_tick_for_the_line() -> None:
    typist = Typist("10", "20", "30", "40")
    project = Project(read_line=typist)
    project.run('newturtle "t t, forever [fd readword]', ticks=3)
    assert project.page.turtles["t"].page_pose().y == pytest.approx(60)
    assert project.page.tick == 3
    printed = project.run("", ticks=3)  # one more line, then the input ends
    assert printed == (
        "t (tick 5): line 1, column 29: readword has nothing to read: the input has ended\n"
    )
    assert project.page.turtles["t"].page_pose().y == pytest.approx(100)


def test_a_recomputation_reads_the_typed_lines_again_without_asking() -> None:
    typist = Typist("10", "20", "30")
    project = Project(read_line=typist)
    project.run('newturtle "t t, forever [fd readword]', ticks=3)
    asked = len(typist.prompts)
    project.set_initial("t", position=(5, 0))
    assert len(typist.prompts) == asked
    pose = project.page.turtles["t"].page_pose()
    assert (pose.x, pose.y) == (pytest.approx(5), pytest.approx(60))


def test_reset_keeps_the_reader() -> None:
    project = Project(read_line=Typist("one", "two"))
    assert project.run("print readword") == "one\n"
    project.reset()
    assert project.run("print readword") == "two\n"
