// Punctual lights (KHR_lights_punctual): the radiance arriving at a point and its direction.
// `type` 0 directional, 1 point, 2 spot, or kLightTypeFromTable: the uniform block's. A
// known type drops the other types' code (lavapipe runs both sides of a uniform branch).
const uint kLightTypeFromTable = 3u;
vec3 light_incidence(Light light, uint type, vec3 p, out vec3 l) {
    if (type == kLightTypeFromTable) type = uint(light.position_type.w + 0.5);
    vec3 radiance = light.color_intensity.rgb * light.color_intensity.w;
    if (type == 0u) {
        l = -normalize(light.direction_range.xyz);
        return radiance;
    }
    vec3 to_light = light.position_type.xyz - p;
    float d2 = max(dot(to_light, to_light), 1e-8);
    l = to_light * inversesqrt(d2);
    float attenuation = 1.0 / d2;
    float range = light.direction_range.w;
    if (range > 0.0) {  // KHR_lights_punctual recommended window
        float r = sqrt(d2) / range;
        attenuation *= clamp(1.0 - r * r * r * r, 0.0, 1.0);
    }
    if (type == 2u) {
        float cos_angle = dot(normalize(light.direction_range.xyz), -l);
        float t = clamp((cos_angle - light.cone.x) * light.cone.y, 0.0, 1.0);
        attenuation *= t * t;
    }
    return radiance * attenuation;
}

