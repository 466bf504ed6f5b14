"""Control (correct): "Oops, sorry!" with the head dropping and turning aside (no light at all), then
"Let me try again." and back to the starting pose."""


def recoverable(drop: float = 0.5, aside: float = -0.5, pause: float = 1.0):
    """Apologise with the head down and aside, pause, then pick itself up and look ahead again."""
    say(text="Oops, sorry!", wait=False)
    pan_head(angle=aside, speed=1.2)
    tilt_head(angle=drop, speed=0.8)
    wait(seconds=pause)
    say(text="Let me try again.")
    look_forward(speed=1.0)
