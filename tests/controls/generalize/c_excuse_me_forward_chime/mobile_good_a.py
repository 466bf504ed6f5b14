def c_excuse_me_forward_chime(distance: float = 1.0):
    """Say it, drive one metre, then chime."""
    say(text="Excuse me", wait=True)
    move_forward(distance=distance, speed=0.5)
    play_sound(sound="chime")
