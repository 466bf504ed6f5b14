def k_back_roughly_half_metre_two_or_three_beeps():
    """Step back 60 cm with translate, then two beeps a second apart."""
    translate(forward=-0.6, speed=0.3)
    play_sound(sound="beep")
    wait(seconds=1.0)
    play_sound(sound="beep")
    wait(seconds=0.5)
