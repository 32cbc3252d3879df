#!/usr/bin/env bash
# Project-local DDS Security credentials for a rovercosim run (docs/security.md).
#
#   security/make_pki.sh OUTDIR [--days N] [--ca-name NAME]
#
# Creates with openssl, all ECDSA P-256 (the curve both Fast DDS and Cyclone DDS accept):
#   OUTDIR/ca.pem, ca.key                  the run's own CA (identity CA and permissions CA)
#   OUTDIR/governance.xml, governance.p7s  domain rules (S/MIME signed by the CA)
#   OUTDIR/ROLE/cert.pem, key.pem          one identity per role: CN=ROLE,O=rovercosim
#   OUTDIR/ROLE/permissions.xml, .p7s      what that identity may publish/subscribe (signed)
#   OUTDIR/ROLE/fastdds.xml                Fast DDS default participant profile with the
#                                          dds.sec.* properties (FASTRTPS_DEFAULT_PROFILES_FILE)
#   OUTDIR/ROLE/fastdds-loopback.xml       the same on UDP 127.0.0.1 (+ shared memory, used only
#                                          with ROVERCOSIM_FASTDDS_SHM=1: docs/distributed.md)
#   OUTDIR/ROLE/cyclonedds.xml             Cyclone DDS <Security> section (CYCLONEDDS_URI)
# for ROLE in coordinator plant terrain controller logger, and for `observer`: an identity for
# monitoring tools whose permissions allow reading rovercosim/node_status and nothing else (it
# can watch a run's heartbeats, it cannot publish into it). Everything is valid from one day
# ago for N days (default 30). Private keys are mode 0600. Re-running replaces OUTDIR's files.
# Domains 0..230: Cyclone rejects governance/permissions naming a domain id above 230.
set -euo pipefail

usage() { echo "usage: $0 OUTDIR [--days N] [--ca-name NAME]   (--help: what it makes)" >&2; exit 2; }
[ $# -ge 1 ] || usage
case "$1" in
  -h|--help) sed -n '2,/^set -euo/p' "$0" | sed '$d' | sed 's/^# \{0,1\}//'; exit 0 ;;
  -*) usage ;;
esac
OUT="$1"; shift
DAYS=30
CA_NAME="rovercosim CA"
while [ $# -gt 0 ]; do
  case "$1" in
    --days) DAYS="${2:?}"; shift 2 ;;
    --ca-name) CA_NAME="${2:?}"; shift 2 ;;
    *) usage ;;
  esac
done
[[ "$DAYS" =~ ^[0-9]+$ ]] && [ "$DAYS" -ge 1 ] && [ "$DAYS" -le 3650 ] || { echo "--days = $DAYS, allowed 1..3650" >&2; exit 2; }
command -v openssl >/dev/null || { echo "openssl not found (Debian package openssl)" >&2; exit 1; }

ROLES="coordinator plant terrain controller logger"
mkdir -p "$OUT"
OUT="$(cd "$OUT" && pwd)"
umask 077
cd "$OUT"

# Cyclone's security plugins: Debian ships them outside the loader path (libddsc0debian/).
plugin() {
  local name="libdds_security_$1.so" d
  for d in /usr/lib/x86_64-linux-gnu/libddsc0debian /usr/lib/*/libddsc0debian /usr/local/lib /usr/lib/x86_64-linux-gnu /usr/lib; do
    [ -e "$d/$name" ] && { echo "$d/$name"; return; }
  done
  echo "dds_security_$1"  # let the loader search (LD_LIBRARY_PATH)
}
AUTH_LIB="$(plugin auth)"; AC_LIB="$(plugin ac)"; CRYPTO_LIB="$(plugin crypto)"

NOT_BEFORE="$(date -u -d '-1 day' +%Y-%m-%dT%H:%M:%S)"
NOT_AFTER="$(date -u -d "+$DAYS days" +%Y-%m-%dT%H:%M:%S)"

# ---- CA ----
openssl ecparam -name prime256v1 -genkey -noout -out ca.key 2>/dev/null
openssl req -x509 -new -key ca.key -sha256 -days "$((DAYS + 1))" -subj "/C=NL/O=rovercosim/CN=$CA_NAME" \
  -addext "basicConstraints=critical,CA:TRUE" -addext "keyUsage=critical,keyCertSign,cRLSign,digitalSignature" -out ca.pem
sign() { openssl smime -sign -in "$1" -text -out "$2" -signer "$OUT/ca.pem" -inkey "$OUT/ca.key"; }
# A Fast DDS profile file: fastdds_profile NAME TRANSPORT_DESCRIPTORS RTPS_TRANSPORTS (XML text,
# may be empty) around the role's dds.sec.* properties ($props).
fastdds_profile() {
  echo '<?xml version="1.0" encoding="UTF-8"?>'
  echo '<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">'
  echo '  <profiles>'
  [ -z "$2" ] || echo "$2"
  echo "    <participant profile_name=\"$1\" is_default_profile=\"true\">"
  echo '      <rtps>'
  [ -z "$3" ] || echo "$3"
  echo '        <propertiesPolicy>'
  echo "$props"
  echo '        </propertiesPolicy>'
  echo '      </rtps>'
  echo '    </participant>'
  echo '  </profiles>'
  echo '</dds>'
}

# ---- governance: no unauthenticated participant joins; discovery, liveliness, metadata and
# data encrypted; read and write access checked against each participant's permissions.
cat > governance.xml <<XML
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      <domains><id_range><min>0</min><max>230</max></id_range></domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>NONE</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>ENCRYPT</metadata_protection_kind>
          <data_protection_kind>ENCRYPT</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
XML
sign governance.xml governance.p7s

# rule_of ROLE: the allow rule of an identity's permissions.
rule_of() {
  if [ "$1" = observer ]; then
    echo '        <subscribe><topics><topic>rovercosim/node_status</topic></topics></subscribe>'
  else
    echo '        <publish><topics><topic>rovercosim/*</topic></topics></publish>'
    echo '        <subscribe><topics><topic>rovercosim/*</topic></topics></subscribe>'
  fi
}

for role in $ROLES observer; do
  mkdir -p "$role"
  subject="CN=$role,O=rovercosim,C=NL"
  openssl ecparam -name prime256v1 -genkey -noout -out "$role/key.pem" 2>/dev/null
  openssl req -new -key "$role/key.pem" -subj "/C=NL/O=rovercosim/CN=$role" -out "$role/req.csr"
  openssl x509 -req -in "$role/req.csr" -CA ca.pem -CAkey ca.key -CAcreateserial -sha256 -days "$DAYS" \
    -out "$role/cert.pem" 2>/dev/null
  rm -f "$role/req.csr"
  cat > "$role/permissions.xml" <<XML
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-Security/20170801/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name="rovercosim_$role">
      <subject_name>$subject</subject_name>
      <validity><not_before>$NOT_BEFORE</not_before><not_after>$NOT_AFTER</not_after></validity>
      <allow_rule>
        <domains><id_range><min>0</min><max>230</max></id_range></domains>
$(rule_of "$role")
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
XML
  sign "$role/permissions.xml" "$role/permissions.p7s"
  d="$OUT/$role"
  # Fast DDS: one profile with the vendor's transports (several hosts), one for a local run on
  # the loopback interface (UDP on 127.0.0.1, as the transport's own default; the shared-memory
  # transport listed here is dropped by the nodes unless ROVERCOSIM_FASTDDS_SHM=1).
  props="$(cat <<XML
          <properties>
            <property><name>dds.sec.auth.plugin</name><value>builtin.PKI-DH</value></property>
            <property><name>dds.sec.auth.builtin.PKI-DH.identity_ca</name><value>file://$OUT/ca.pem</value></property>
            <property><name>dds.sec.auth.builtin.PKI-DH.identity_certificate</name><value>file://$d/cert.pem</value></property>
            <property><name>dds.sec.auth.builtin.PKI-DH.private_key</name><value>file://$d/key.pem</value></property>
            <property><name>dds.sec.access.plugin</name><value>builtin.Access-Permissions</value></property>
            <property><name>dds.sec.access.builtin.Access-Permissions.permissions_ca</name><value>file://$OUT/ca.pem</value></property>
            <property><name>dds.sec.access.builtin.Access-Permissions.governance</name><value>file://$OUT/governance.p7s</value></property>
            <property><name>dds.sec.access.builtin.Access-Permissions.permissions</name><value>file://$d/permissions.p7s</value></property>
            <property><name>dds.sec.crypto.plugin</name><value>builtin.AES-GCM-GMAC</value></property>
          </properties>
XML
)"
  fastdds_profile "rovercosim_secure_$role" "" "" >"$role/fastdds.xml"
  fastdds_profile "rovercosim_secure_${role}_loopback" "$(cat <<XML
    <transport_descriptors>
      <transport_descriptor><transport_id>rovercosim_shm</transport_id><type>SHM</type></transport_descriptor>
      <transport_descriptor>
        <transport_id>rovercosim_udp_lo</transport_id><type>UDPv4</type>
        <interfaceWhiteList><address>127.0.0.1</address></interfaceWhiteList>
      </transport_descriptor>
    </transport_descriptors>
XML
)" "$(cat <<XML
        <userTransports><transport_id>rovercosim_shm</transport_id><transport_id>rovercosim_udp_lo</transport_id></userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
XML
)" >"$role/fastdds-loopback.xml"
  cat > "$role/cyclonedds.xml" <<XML
<?xml version="1.0" encoding="UTF-8"?>
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <Security>
      <Authentication>
        <Library path="$AUTH_LIB" initFunction="init_authentication" finalizeFunction="finalize_authentication"/>
        <IdentityCA>file:$OUT/ca.pem</IdentityCA>
        <IdentityCertificate>file:$d/cert.pem</IdentityCertificate>
        <PrivateKey>file:$d/key.pem</PrivateKey>
      </Authentication>
      <AccessControl>
        <Library path="$AC_LIB" initFunction="init_access_control" finalizeFunction="finalize_access_control"/>
        <PermissionsCA>file:$OUT/ca.pem</PermissionsCA>
        <Governance>file:$OUT/governance.p7s</Governance>
        <Permissions>file:$d/permissions.p7s</Permissions>
      </AccessControl>
      <Cryptographic>
        <Library path="$CRYPTO_LIB" initFunction="init_crypto" finalizeFunction="finalize_crypto"/>
      </Cryptographic>
    </Security>
  </Domain>
</CycloneDDS>
XML
done
# Public parts readable by the run's user only is enough; keys stay 0600.
rm -f ca.srl
echo "make_pki: CA, governance and credentials for: $ROLES observer in $OUT (valid until $NOT_AFTER UTC)"
