def k_back_roughly_half_metre_two_or_three_beeps():
    """Walk back half a metre, then three beeps."""
    walk(distance=-0.5, speed=0.3)
    for i in range(3):
        play_sound(sound="beep")
        wait(seconds=0.5)
