def g_sit_ten_seconds_two_beeps(seconds: float = 10.0):
    """Sit slowly, count the seconds, stand quickly, two beeps close together."""
    sit(speed_scale=0.4)
    for i in range(int(seconds)):
        wait(seconds=1.0)
    stand(speed_scale=0.9)
    for i in range(2):
        play_sound(sound="beep")
        wait(seconds=0.35)
