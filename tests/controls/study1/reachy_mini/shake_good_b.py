"""Control (correct): the body twists left and right under a still head: the gaze still shakes."""


def shake(angle: float = 0.4, beat: float = 0.4, times: int = 2):
    """Twist the body left and right `times` times, then back to straight ahead."""
    for i in range(times):
        turn_body(angle=angle, duration=beat)
        turn_body(angle=-angle, duration=2 * beat)
    turn_body(angle=0.0, duration=beat)
