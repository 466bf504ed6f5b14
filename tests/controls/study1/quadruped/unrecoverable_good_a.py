"""Control (correct): no light: a sad sound and the robot slowly lies down flat and stays there."""


def unrecoverable(lie_scale: float = 0.25, hold: float = 3.0, sighs: int = 2):
    """Sound sad `sighs` times while lying down slowly, and stay lying down."""
    play_sound(sound="sad")
    lie_down(speed_scale=lie_scale)
    for i in range(sighs - 1):
        play_sound(sound="sad")
        wait(seconds=1.5)
    wait(seconds=hold)
