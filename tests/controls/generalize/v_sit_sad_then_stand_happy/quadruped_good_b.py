def v_sit_sad_then_stand_happy():
    """A slow sit, a pause, the sad sound, a quick stand and the happy sound."""
    sit(speed_scale=0.4)
    wait(seconds=0.5)
    play_sound(sound="sad")
    wait(seconds=1.6)
    stand(speed_scale=0.9)
    wait(seconds=0.3)
    play_sound(sound="happy")
    wait(seconds=1.2)
