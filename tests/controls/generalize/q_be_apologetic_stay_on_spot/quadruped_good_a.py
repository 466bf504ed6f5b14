def q_be_apologetic_stay_on_spot():
    """Crouches with its nose down and the sad sound, holds it, then stands."""
    set_body_pose(height=-0.12, pitch=0.3, speed_scale=0.5)
    play_sound(sound="sad")
    wait(seconds=1.5)
    stand(speed_scale=0.5)
