"""Control (correct): no light: a sad sound as the body sinks with its nose down; then it stands back up and
plays a happy sound."""


def recoverable(sink: float = 0.12, nose: float = 0.2, pause: float = 1.2):
    """Sound sad and sink nose-down, pause, then stand up again with a happy sound."""
    play_sound(sound="sad")
    set_body_pose(height=-sink, pitch=nose, speed_scale=0.4)
    wait(seconds=pause)
    stand(speed_scale=0.5)
    play_sound(sound="happy")
