def announce_yourself_without_startling(closer: float = 0.8, speed: float = 0.3):
    """Come a little closer slowly, then a gentle chime followed by a quiet hello from 2 m away."""
    move_forward(distance=closer, speed=speed)
    p = nearest_person()
    if p is None:
        return
    play_sound(sound="chime")
    wait(seconds=1.0)
    say(text="Hi there.")
    wait(seconds=2.0)
