def c_excuse_me_forward_chime():
    """Say it while already rolling (wrong: the drive starts before the words are over)."""
    say(text="Excuse me", wait=False)
    move_forward(distance=1.0, speed=0.5)
    play_sound(sound="chime")
