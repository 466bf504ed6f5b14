"""Control (wrong): red light and a sad sound while the head drops; it shows green, but the head stays down:
it never pulls itself together."""


def recoverable(drop: float = 0.5, regret: float = 1.5):
    """Red and sad, head down; then green, still with the head down."""
    set_light(color="red", pattern="solid")
    play_sound(sound="sad")
    tilt_head(angle=drop, speed=0.8)
    wait(seconds=regret)
    set_light(color="green", pattern="solid", duration=2.0)
