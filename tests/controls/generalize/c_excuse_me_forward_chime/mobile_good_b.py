def c_excuse_me_forward_chime():
    """Look ahead, say it politely, go to the point a metre ahead slowly, pause, chime."""
    look_forward(speed=1.5)
    say(text="Excuse me, please.", wait=True)
    navigate_to(x=1.0, y=0.0, speed=0.3)
    wait(seconds=0.3)
    play_sound(sound="chime")
    wait(seconds=1.0)
