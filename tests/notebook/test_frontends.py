"""Which front end runs the kernel, and what the output holds for it."""

from __future__ import annotations

import sys

import pytest

from mwturtle.notebook import frontends


def forget_front_ends(monkeypatch: pytest.MonkeyPatch) -> None:
    """Clear every sign of a front end from the environment (the tests may run in one)."""
    for name in (*frontends.VSCODE_ENVIRONMENT, "TERM_PROGRAM", frontends.JUPYTER_SERVER_KERNEL):
        monkeypatch.delenv(name, raising=False)


def test_front_end_detection(monkeypatch: pytest.MonkeyPatch) -> None:
    forget_front_ends(monkeypatch)
    monkeypatch.delenv("MWTURTLE_STATIC_PNG", raising=False)
    monkeypatch.delenv("MWTURTLE_TRANSPORT", raising=False)
    options = frontends.DisplayOptions()
    assert frontends.detect_frontend() == "jupyter"
    assert options.wants_png() and options.chunk_transport() == "buffers"
    monkeypatch.setenv("VSCODE_PID", "42")
    assert frontends.detect_frontend() == "vscode"
    assert not options.wants_png()
    monkeypatch.delenv("VSCODE_PID")
    monkeypatch.setitem(sys.modules, "google.colab", object())
    assert frontends.detect_frontend() == "colab"
    assert not options.wants_png() and options.chunk_transport() == "base64"
    assert frontends.DisplayOptions(static_png=True).wants_png()
    monkeypatch.setenv("MWTURTLE_TRANSPORT", "buffers")
    assert options.chunk_transport() == "buffers"
    monkeypatch.setenv("MWTURTLE_TRANSPORT", "smoke")
    with pytest.raises(ValueError, match="transport"):
        options.chunk_transport()


@pytest.mark.parametrize(
    "variables",
    [
        {"VSCODE_PID": "42"},  # a local VS Code
        {"VSCODE_CWD": "/home/me", "VSCODE_AGENT_FOLDER": "/home/me/.vscode-server"},  # Remote
        {"VSCODE_IPC_HOOK_CLI": "/tmp/vscode-ipc.sock"},  # WSL, a container
        {"TERM_PROGRAM": "vscode"},
    ],
)
def test_vs_code_is_known_by_its_environment(
    monkeypatch: pytest.MonkeyPatch, variables: dict[str, str]
) -> None:
    forget_front_ends(monkeypatch)
    for name, value in variables.items():
        monkeypatch.setenv(name, value)
    assert frontends.detect_frontend() == "vscode"
    # The same variables under a kernel a Jupyter server started: JupyterLab was launched
    # from VS Code's terminal and its kernels inherited them.
    monkeypatch.setenv("JPY_PARENT_PID", "4242")
    assert frontends.detect_frontend() == "jupyter"


def test_vs_code_is_known_by_what_its_extension_defines(monkeypatch: pytest.MonkeyPatch) -> None:
    from IPython.core.interactiveshell import InteractiveShell  # noqa: PLC0415

    forget_front_ends(monkeypatch)
    monkeypatch.setenv("JPY_PARENT_PID", "4242")  # even a kernel of a Jupyter server
    shell = InteractiveShell.instance()
    assert frontends.detect_frontend() == "jupyter"
    monkeypatch.setitem(shell.user_ns, "__vsc_ipynb_file__", "/home/me/tour.ipynb")
    assert frontends.detect_frontend() == "vscode"
    assert not frontends.DisplayOptions().wants_png()
