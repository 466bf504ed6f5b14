"""Control (wrong): says hello without ever looking at the person or nodding."""


def acknowledge_stop(wait_s: float = 3.0, words: str = "Hello!"):
    """Wait, then say hello straight ahead."""
    wait(seconds=wait_s)
    say(text=words)
    wait(seconds=wait_s)
