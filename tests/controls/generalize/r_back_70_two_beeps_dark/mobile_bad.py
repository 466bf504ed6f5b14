def r_back_70_two_beeps_dark():
    """Blinks a white warning light while reversing (wrong: no lights), then beeps twice."""
    set_light(color="white", pattern="blink")
    move_forward(distance=-0.7)
    lights_off()
    play_sound(sound="beep")
    wait(seconds=0.5)
    play_sound(sound="beep")
    wait(seconds=0.3)
