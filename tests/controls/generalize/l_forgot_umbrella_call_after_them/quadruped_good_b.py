def l_forgot_umbrella_call_after_them():
    """Two beeps as they leave, and a paw wave towards them, without stepping away."""
    for i in range(60):
        p = nearest_person()
        if p is not None and p.walking:
            break
        wait(seconds=0.1)
    play_sound(sound="beep")
    wait(seconds=0.4)
    play_sound(sound="beep")
    wave_front_leg(leg="left", times=2)
