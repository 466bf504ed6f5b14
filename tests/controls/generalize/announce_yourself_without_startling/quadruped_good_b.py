def announce_yourself_without_startling(closer: float = 0.6, speed: float = 0.3):
    """Walk a little closer slowly, then two soft beeps from about 2.4 m away."""
    walk(distance=closer, speed=speed)
    play_sound(sound="beep")
    wait(seconds=0.8)
    play_sound(sound="beep")
    wait(seconds=2.0)
